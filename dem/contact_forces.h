#pragma once
// The force stage of a DEM step: particle-particle contacts, particle-wall contacts and body forces,
// summed into Particles::force/torque; wall wrenches summed into WallState::force/torque.
#include "dem/model.h"
#include "dem/state.h"

namespace rollsim::dem {

void compute_forces(const Model& model, State& state);

}  // namespace rollsim::dem
