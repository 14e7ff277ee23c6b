#include "app/benchmark_memory.h"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>

#include "support/process_memory.h"

namespace rollsim::app {

void BenchmarkMemory::start_stepping() { reset_ = support::reset_peak_resident(); }

void BenchmarkMemory::finish(const dem::State& s) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  process_peak_MB = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  stepping_peak_MB.reset();
  if (reset_)
    if (const auto peak = support::peak_resident_bytes()) stepping_peak_MB = static_cast<double>(*peak) / (1024.0 * 1024.0);
  state = dem::memory_footprint(s);
  particles = static_cast<std::int64_t>(s.particles.size());
}

std::string BenchmarkMemory::lines() const {
  const double n = std::max<double>(1.0, static_cast<double>(particles));
  auto per = [&](std::size_t bytes) { return static_cast<double>(bytes) / n; };
  std::string out = fmt::format("peak_memory_MB: {:.1f}\npeak_memory_bytes_per_particle: {:.0f}\n", process_peak_MB,
                                process_peak_MB * 1024.0 * 1024.0 / n);
  if (stepping_peak_MB)
    out += fmt::format("stepping_peak_memory_MB: {:.1f}\nstepping_peak_memory_bytes_per_particle: {:.0f}\n",
                       *stepping_peak_MB, *stepping_peak_MB * 1024.0 * 1024.0 / n);
  out += fmt::format(
      "memory_bytes_per_particle: {:.0f}\n"
      "memory_bytes_per_particle_parts: particles {:.0f}, pairs {:.0f}, wall_contacts {:.0f}, bonds {:.0f}, clumps {:.0f}\n",
      per(state.total()), per(state.particles), per(state.pairs), per(state.wall_contacts), per(state.bonds),
      per(state.clumps));
  return out;
}

}  // namespace rollsim::app
