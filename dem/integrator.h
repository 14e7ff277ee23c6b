#pragma once
// Velocity Verlet (kick-drift-kick), symplectic for translation and for the rotation of spheres
// (isotropic inertia: the angular velocity needs no orientation to integrate). Forces are evaluated at
// the drifted positions with half-step velocities, as LIGGGHTS' nve/sphere does.
#include "dem/particles.h"

namespace rollsim::dem {

// v += dt/2 F/m; w += dt/2 T/I
void half_kick(Particles& p, double dt);
// x += dt v
void drift(Particles& p, double dt);

}  // namespace rollsim::dem
