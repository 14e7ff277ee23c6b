#include "dem/integrator.h"

namespace rollsim::dem {

void half_kick(Particles& p, double dt) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
    p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
  }
}

void drift(Particles& p, double dt) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    p.position[i] += dt * p.velocity[i];
  }
}

}  // namespace rollsim::dem
