#pragma once
// The process's resident memory as Linux reports it (/proc/self/status): the current resident set and its
// high-water mark, which can be reset (/proc/self/clear_refs, since Linux 4.0) so that a benchmark measures the
// peak of its timed steps apart from the peak of reading its input. Elsewhere the figures are absent.
#include <cstddef>
#include <optional>

namespace rollsim::support {

std::optional<std::size_t> resident_bytes();       // VmRSS
std::optional<std::size_t> peak_resident_bytes();  // VmHWM: since the start, or since the last reset
// Resets the high-water mark to the current resident set; false where the system does not allow it.
bool reset_peak_resident();

}  // namespace rollsim::support
