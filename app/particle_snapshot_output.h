#pragma once
// One particle snapshot of a run into run.h5, with the fields the scene's output.fields asks for:
// shared by the bed's stepping loop and the machine's pass, so a pass's snapshots continue the run's.
#include <string>
#include <vector>

#include "dem/io/hdf5_run_writer.h"
#include "dem/state.h"

namespace rollsim::app {

// Which optional fields a snapshot holds (position, radius and id always).
struct SnapshotFields {
  bool velocity = false, angular_velocity = false, force = false, material = false, body = false;
  explicit SnapshotFields(const std::vector<std::string>& names);
};

void write_particle_snapshot(dem::io::Hdf5RunWriter& writer, const dem::State& state, const SnapshotFields& fields);

}  // namespace rollsim::app
