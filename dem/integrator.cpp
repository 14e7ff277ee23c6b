#include "dem/integrator.h"
#include "dem/parallel.h"

#include <omp.h>

#include <algorithm>
#include <limits>

namespace rollsim::dem {

void half_kick(Particles& p, double dt, bool brake) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    kick_particle(p, i, h, brake);
  }
}

void drift(Particles& p, double dt) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    p.position[i] += dt * p.velocity[i];
  }
}

double kick_drift(Particles& p, double dt, const std::vector<Vec3>& reference, const ThreadBlocks& blocks,
                  const std::vector<std::int32_t>& row_start, bool brake) {
  const size_t n = p.size();
  const int team = static_cast<long>(n) >= kParallelMinItems ? omp_get_max_threads() : 1;
  // the force loop's blocks when they are for this team and this list (not before the first force evaluation,
  // nor after a rebuild changed the list), else equal shares of the particles
  const bool by_blocks = blocks.threads() == team && row_start.size() == n + 1;
  const bool track = reference.size() == n;
  const double h = 0.5 * dt;
  double max_sq = 0.0;
#pragma omp parallel num_threads(team) reduction(max : max_sq) if (team > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const auto [begin, end] = by_blocks && nt == team
                                  ? blocks.rows(row_start, n, t)
                                  : std::pair<size_t, size_t>{n * static_cast<size_t>(t) / static_cast<size_t>(nt),
                                                              n * static_cast<size_t>(t + 1) / static_cast<size_t>(nt)};
    for (size_t i = begin; i < end; ++i) {
      // a rigid clump's member is moved by its clump (clump_kick_drift sets its pose, twist and displacement),
      // so kicking and drifting it here was a tenth of the stacking box's step spent on values overwritten
      if (p.clump[i] >= 0) continue;
      kick_particle(p, i, h, brake);
      p.position[i] += dt * p.velocity[i];
      if (track) max_sq = std::max(max_sq, (p.position[i] - reference[i]).squaredNorm());
    }
  }
  return track ? max_sq : std::numeric_limits<double>::infinity();
}

}  // namespace rollsim::dem
