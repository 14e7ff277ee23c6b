#pragma once
// Per-contact history: the state a contact carries from step to step. One record type holds the slots of
// every part (LAMMPS concatenates per-part slots with offsets instead; with five slots and a handful of parts a
// record is simpler and lets the compiler keep it in registers). The pair list stores it slot by slot, only the
// slots the law's parts keep (dem/neighbors/pair_histories.h; docs/architecture.md, "Memory").
//
// Whether a contact is touching is kept beside the records, one byte per contact (PairList::touching),
// so the force loop reads a record only for contacts that are in touch.
//
// Orientation: a pair record belongs to the ordered pair (i, j) of the neighbour list; vector slots are
// quantities of i relative to j, so swapping i and j negates them (see flip()).
#include "dem/types.h"

namespace rollsim::dem {

struct ContactHistory {
  Vec3 tangential_displacement = Vec3::Zero();  // m, Mindlin spring stretch of i relative to j
  Vec3 rolling_torque = Vec3::Zero();           // N m, EPSD rolling spring torque on i
  // the normal part's own value, named by the part that keeps it (PartDescriptor::history): EEPA's
  // plastic_overlap_n, delta_p^n in m^n (dem/contact/parts/eepa_normal.h); unused by Hertz, Hooke and JKR
  double normal_state = 0.0;

  void flip() {
    tangential_displacement = -tangential_displacement;
    rolling_torque = -rolling_torque;
  }
};

}  // namespace rollsim::dem
