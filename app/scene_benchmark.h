#pragma once
// `rollsim bench scene`: N steps of any scene, timed part by part, so that the scenes users run are measured as
// the settled-bed benchmark is (README, "Where a scene's time goes"). The scene is compiled as `rollsim run` compiles it (its
// --set overrides too), or its particles are taken from a saved state (`output.state_file` of a run: a settled
// bed, a pile at rest); then warm-up steps untimed, then the timed steps with dem::StepProfile on.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/benchmark_memory.h"
#include "dem/step_profile.h"

namespace rollsim::app {

struct SceneBenchmarkOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // key=value, as `rollsim run --set`
  std::filesystem::path from_state;    // empty: the scene's own state at t = 0; else the saved state at its time
  std::int64_t warmup_steps = 200;
  std::int64_t timed_steps = 2000;
  int threads = 0;                     // 0: OpenMP default
};

struct SceneBenchmarkResult {
  std::string scene_name;
  std::int64_t particles = 0;          // at the end of the timed steps
  int threads = 0;
  double time_step_s = 0.0;
  double timed_wall_s = 0.0;
  double timed_cpu_s = 0.0;            // of all threads (robust to a busy machine)
  double particle_steps_per_s = 0.0;
  double contacts_per_particle = 0.0;  // touching pairs counted at both ends, plus wall contacts
  double listed_pairs_per_particle = 0.0;
  std::int64_t bonds = 0, clumps = 0;
  BenchmarkMemory memory;              // the process's peak, the timed steps' peak, the state's arrays by part
  dem::StepProfile profile;            // of the timed steps
};

SceneBenchmarkResult run_scene_benchmark(const SceneBenchmarkOptions& options);

// `key: value` lines (particle_steps_per_s first), then one line per part of the step with its share.
std::string format_scene_benchmark(const SceneBenchmarkResult& r);

}  // namespace rollsim::app
