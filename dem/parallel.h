#pragma once
// Below this many items a loop runs on one thread: the fork/join of an OpenMP region costs more than
// the loop, and on a loaded machine a barrier can wait a whole scheduler time slice.
namespace rollsim::dem {
inline constexpr long kParallelMinItems = 2048;
}
