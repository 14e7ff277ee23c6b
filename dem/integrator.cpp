#include "dem/integrator.h"
#include "dem/parallel.h"

#include <algorithm>
#include <limits>

namespace rollsim::dem {

void half_kick(Particles& p, double dt) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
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

double kick_drift(Particles& p, double dt, const std::vector<Vec3>& reference) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double h = 0.5 * dt;
  const bool track = reference.size() == p.size();
  double max_sq = 0.0;
#pragma omp parallel for schedule(static) reduction(max : max_sq) if (n >= kParallelMinItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
    p.position[i] += dt * p.velocity[i];
    if (track) max_sq = std::max(max_sq, (p.position[i] - reference[i]).squaredNorm());
  }
  return track ? max_sq : std::numeric_limits<double>::infinity();
}

}  // namespace rollsim::dem
