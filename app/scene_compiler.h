#pragma once
// SceneSpec -> dem::Model + dem::State (MuJoCo's mj_compile): materials and the interaction table,
// walls with their shapes (meshes loaded from their files), particles from region fills and LAMMPS
// data files, and the time step chosen from, or checked against, the Rayleigh time. Everything that
// can be refused is refused here, before a run creates any file; every error is a SceneError at the
// key it is about.
#include "app/scene_spec.h"
#include "dem/model.h"
#include "dem/state.h"
#include "dem/time_step.h"

namespace rollsim::app {

struct CompiledScene {
  dem::Model model;              // finalized
  dem::State state;              // particles at rest or with their LAMMPS velocities, t = 0
  dem::TimeStepLimits limits;    // Rayleigh time of the particles present at t = 0
  bool unstable_step_allowed = false;  // dt is above the stable bound and allow_unstable_step let it through
};

CompiledScene compile(const SceneSpec& spec);

}  // namespace rollsim::app
