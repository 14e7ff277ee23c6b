#pragma once
// Per-contact history: the state a contact carries from step to step. One fixed record holds the slots
// of every part (LAMMPS concatenates per-part slots with offsets instead; with five slots and a handful of
// parts a fixed record is simpler, lets the compiler keep it in registers, and costs a few bytes per pair
// for parts not in use — see docs/architecture.md).
//
// Orientation: a pair record belongs to the ordered pair (i, j) of the neighbour list; vector slots are
// quantities of i relative to j, so swapping i and j negates them (see flip()).
#include "dem/types.h"

namespace rollsim::dem {

struct ContactHistory {
  Vec3 tangential_displacement = Vec3::Zero();  // m, Mindlin spring stretch of i relative to j
  Vec3 rolling_torque = Vec3::Zero();           // N m, EPSD rolling spring torque on i
  double scalar0 = 0.0;                         // reserved for cohesion / plasticity parts
  std::uint32_t flags = 0;                      // bit 0: in contact during the last step

  static constexpr std::uint32_t kTouching = 1u;

  bool touching() const { return (flags & kTouching) != 0; }
  void reset() { *this = ContactHistory{}; }
  void flip() {
    tangential_displacement = -tangential_displacement;
    rolling_torque = -rolling_torque;
  }
};

}  // namespace rollsim::dem
