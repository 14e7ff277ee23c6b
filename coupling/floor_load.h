#pragma once
// What a floor of load cells under the bed would read: the vertical load the particles put on the scene's own walls
// (the bin: floor and sides), at the points where they touch them. Read on the bed at rest before a pass and again
// under each roller during it, the difference is the part of the roller's load the floor carries directly below
// the roller (MachinePass, BodySample::floor_load_N): near the roller's whole load the bed is too shallow and the
// floor props the roller up; near none the load spreads through the soil before it reaches the floor.
#include <cstddef>
#include <vector>

#include "dem/state.h"

namespace rollsim::coupling {

struct FloorLoad {
  // one entry per touching particle-wall contact: where it touches, m, and the load it puts down on the wall, N
  // (the downward component of the particle's force on the wall)
  std::vector<double> x_m, y_m, load_N;

  // The load on the contacts inside [lo_x, hi_x] x [lo_y, hi_y], N.
  double within(double lo_x, double hi_x, double lo_y, double hi_y) const;
};

// The contacts of the state's particles with its first `scene_walls` walls (the scene's own; the rollers' walls,
// which follow them in a pass's model, are left out), from the forces of the state's last step.
FloorLoad floor_load(const dem::State& state, std::size_t scene_walls);

}  // namespace rollsim::coupling
