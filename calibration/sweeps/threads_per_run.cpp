#include "calibration/sweeps/threads_per_run.h"

#include <sched.h>

#include <algorithm>
#include <cstdlib>

namespace rollsim::calibration {

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return 1;
  return std::max(1, CPU_COUNT(&set));
}

int threads_per_run(int cores, int jobs) { return std::max(1, cores / std::max(1, jobs)); }

std::optional<std::string> omp_threads_for_runs(int jobs) {
  if (const char* own = std::getenv("OMP_NUM_THREADS"); own != nullptr && *own != '\0') return std::nullopt;
  return std::to_string(threads_per_run(available_cores(), jobs));
}

}  // namespace rollsim::calibration
