#pragma once
// How many OpenMP threads each run of a local sweep gets. `--jobs N` starts N runs at once, and each run's OpenMP
// would otherwise take every core: N x cores threads on cores cores, whose barriers then spin against each other
// (measured: two runs of a bonded 90 mm clod of 5 mm spheres at once on 2 cores, 155 steps/s each with 2 threads a
// run, 960 with 1). So each run gets cores / N threads (at least one), as a batch
// scheduler gives each job its share, unless the user set OMP_NUM_THREADS, which every run then inherits. A run's
// results do not depend on its thread count (bit for bit), so this changes only how long the sweep takes.
#include <optional>
#include <string>

namespace rollsim::calibration {

// The cores this process may run on (its CPU affinity), at least 1.
int available_cores();

// cores / jobs, at least 1.
int threads_per_run(int cores, int jobs);

// The OMP_NUM_THREADS to give each run of a sweep of `jobs` runs at once: nothing when this process has one of its
// own (the runs inherit it), else threads_per_run(available_cores(), jobs).
std::optional<std::string> omp_threads_for_runs(int jobs);

}  // namespace rollsim::calibration
