#pragma once
// Velocity Verlet (kick-drift-kick), symplectic for translation and for the rotation of spheres
// (isotropic inertia: the angular velocity needs no orientation to integrate). Forces are evaluated at
// the drifted positions with half-step velocities, as LIGGGHTS' nve/sphere does.
#include <vector>

#include "dem/particles.h"

namespace rollsim::dem {

// v += dt/2 F/m; w += dt/2 T/I
void half_kick(Particles& p, double dt);
// x += dt v
void drift(Particles& p, double dt);
// v += dt/2 F/m, w += dt/2 T/I, then x += dt v, in one pass; returns the largest squared distance of a
// particle from its reference position (the neighbour list's build position), m^2.
double kick_drift(Particles& p, double dt, const std::vector<Vec3>& reference);

}  // namespace rollsim::dem
