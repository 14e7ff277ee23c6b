#pragma once
// The force stage of a DEM step: particle-particle contacts, particle-wall contacts and body forces,
// summed into Particles::force/torque; wall wrenches summed into WallState::force/torque.
#include "dem/model.h"
#include "dem/state.h"

namespace rollsim::dem {

// kick_dt > 0 also applies the closing half kick of velocity Verlet (v += kick_dt/2 F/m) in the same
// pass over the particles, which saves a sweep over memory per step.
void compute_forces(const Model& model, State& state, double kick_dt = 0.0);

}  // namespace rollsim::dem
