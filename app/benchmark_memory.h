#pragma once
// The memory figures both benchmarks print: the process's peak resident set (the executable, libraries and input
// included), the peak of the timed steps alone (the high-water mark reset when stepping starts), and the bytes the
// state's arrays hold, by part, per particle (dem/memory_footprint.h), which is what grows with the bed.
#include <cstdint>
#include <optional>
#include <string>

#include "dem/memory_footprint.h"

namespace rollsim::app {

struct BenchmarkMemory {
  double process_peak_MB = 0.0;               // the whole run's resident high-water mark
  std::optional<double> stepping_peak_MB;     // since start_stepping(); absent where it cannot be reset
  dem::MemoryFootprint state;                 // the state's arrays at the end (capacities)
  std::int64_t particles = 0;

  // Resets the resident high-water mark: what follows is the stepping's own peak.
  void start_stepping();
  // Reads the peaks and the state's arrays.
  void finish(const dem::State& state);
  // key: value lines (peak_memory_MB, stepping_peak_memory_MB, memory_bytes_per_particle and its parts).
  std::string lines() const;

 private:
  bool reset_ = false;
};

}  // namespace rollsim::app
