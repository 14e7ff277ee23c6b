#pragma once
// The bytes a state's arrays hold (their capacity, not only their size: what the allocator has given them), by
// part, so that memory per particle is measured where it goes rather than read off the process's resident set,
// which adds the executable, the libraries and whatever setup left behind. LIGGGHTS prints the same kind of
// figure ("Memory usage per processor", its per-atom and neighbour arrays).
#include <cstddef>

#include "dem/state.h"

namespace rollsim::dem {

struct MemoryFootprint {
  std::size_t particles = 0;      // Particles' arrays, bytes
  std::size_t pairs = 0;          // the pair list: rows, partners, transpose, per-pair constants, histories, slots
  std::size_t wall_contacts = 0;  // the wall-contact candidates with their histories
  std::size_t bonds = 0;          // the bond list with its per-particle index
  std::size_t clumps = 0;         // rigid clumps and their members
  std::size_t total() const { return particles + pairs + wall_contacts + bonds + clumps; }
};

MemoryFootprint memory_footprint(const State& state);

}  // namespace rollsim::dem
