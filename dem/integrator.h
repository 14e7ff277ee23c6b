#pragma once
// Velocity Verlet (kick-drift-kick), symplectic for translation and for the rotation of spheres
// (isotropic inertia: the angular velocity needs no orientation to integrate). Forces are evaluated at
// the drifted positions with half-step velocities, as LIGGGHTS' nve/sphere does.
#include <vector>

#include "dem/particles.h"
#include "dem/rolling_brake.h"
#include "dem/thread_blocks.h"

namespace rollsim::dem {

// Particle i's kick of h: v += h F/m, w += h T/I, then with `brake` EDEM's rolling resistance against the spin that
// leaves (dem/rolling_brake.h; brake = uses_rolling_bounds(law): the bounds are not read under the other laws). The one
// kick of the sphere integrator (half_kick, kick_drift, the force loop's closing kick).
inline void kick_particle(Particles& p, size_t i, double h, bool brake) {
  p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
  p.angular_velocity[i] += (h * p.inv_inertia[i]) * p.torque[i];
  if (brake && p.rolling_bound[i] > 0.0)
    p.angular_velocity[i] = braked_spin(p.angular_velocity[i], h * p.inv_inertia[i] * p.rolling_bound[i]);
}

// kick_particle of dt/2 for every particle
void half_kick(Particles& p, double dt, bool brake);
// x += dt v
void drift(Particles& p, double dt);
// v += dt/2 F/m, w += dt/2 T/I, then x += dt v, in one pass; returns the largest squared distance of a
// particle from its reference position (the neighbour list's build position), m^2, or infinity without one.
// Each thread takes the rows the force loop gave it (`blocks` over the pair list's `row_start`): it moves the
// particles whose forces it has just summed, from its own cache, instead of an equal split that hands the
// particles near the boundary to the other core every step (and back in the force loop). Equal shares of the
// particles when the blocks are not for this team or this list.
double kick_drift(Particles& p, double dt, const std::vector<Vec3>& reference, const ThreadBlocks& blocks,
                  const std::vector<std::int32_t>& row_start, bool brake);

}  // namespace rollsim::dem
