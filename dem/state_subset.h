#pragma once
// A part of a state as a state of its own: the chosen particles (in their order), the bonds between two of
// them with their carried forces and moments, and the rigid clumps all of whose members are chosen. What a
// local test needs from a large bed (the penetrometer's column): a clod is kept whole when the caller keeps
// every member of it. The pairs between kept particles go with their contact histories, and the kept particles'
// wall contacts with theirs (by wall index: the new state's walls must start with the old ones, as the
// penetrometer's model adds its walls after the bed's), so that the part goes on from its contacts rather than
// from fresh ones; wall states are not carried (the new state's Simulation places its walls).
#include <vector>

#include "dem/state.h"

namespace rollsim::dem {

// keep: particle indices, increasing, each < state.particles.size(). Throws std::invalid_argument otherwise,
// or when a kept particle's clump has a member that is not kept.
State state_subset(const State& state, const std::vector<ParticleIndex>& keep);

// The state's walls cut to the first wall_count (a machine's pass appends its rollers to the scene's walls): the
// wall states after them and every wall contact with them removed, the other contacts kept with their histories.
void keep_first_walls(State& state, std::size_t wall_count);

// keep extended to whole bodies: every particle of a body (Particles::body >= 0) one of whose particles is
// in `keep`; increasing.
std::vector<ParticleIndex> with_whole_bodies(const Particles& particles, const std::vector<ParticleIndex>& keep);

}  // namespace rollsim::dem
