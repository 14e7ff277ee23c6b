#pragma once
// Where a step's time goes, part by part, for `rollsim bench scene`: a Simulation given one (set_profile) adds the
// wall-clock seconds of each part of every step to it; without one it reads no clock. The parts follow
// Simulation::step: the opening kick and drift of the spheres and of the rigid clumps, the walls' motion, the
// neighbour rebuild, the contact forces (pairs, walls and the closing half kick; with bonds the kick waits for
// them), the bonds, and the clumps' force gathering and closing kick.
#include <cstdint>

namespace rollsim::dem {

struct StepProfile {
  std::int64_t steps = 0;
  std::int64_t neighbor_rebuilds = 0;
  double kick_drift_s = 0.0;        // spheres: half kick and drift
  double clump_kick_drift_s = 0.0;  // rigid clumps: half kick and drift, members placed
  double walls_s = 0.0;             // walls moved to their poses
  double neighbor_s = 0.0;          // the displacement check and the rebuilds
  double contacts_s = 0.0;          // pairs and wall contacts (and the closing half kick without bonds)
  double bonds_s = 0.0;             // parallel bonds and the closing half kick after them
  double clump_forces_s = 0.0;      // rigid clumps: forces gathered, closing half kick
  double total_s() const {
    return kick_drift_s + clump_kick_drift_s + walls_s + neighbor_s + contacts_s + bonds_s + clump_forces_s;
  }
};

}  // namespace rollsim::dem
