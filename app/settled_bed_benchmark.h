#pragma once
// The settled-bed benchmark deck of tools/bench/README.md, built from the same LAMMPS data file
// the peers read: monodisperse soil spheres in an open box, Hertz-Mindlin with CDT rolling friction.
// Settle at dt = 1e-4 s, then time NSTEP steps at dt = 1e-5 s after 500 untimed ones.
#include <cstdint>
#include <filesystem>
#include <string>

#include "app/benchmark_memory.h"

namespace rollsim::app {

struct BenchmarkOptions {
  std::filesystem::path init_file;  // LAMMPS atom_style sphere data file
  std::int64_t settle_steps = 8000;
  std::int64_t warmup_steps = 500;
  std::int64_t timed_steps = 3000;
  int threads = 0;                  // 0: OpenMP default
  std::filesystem::path write_settled;  // if set: the settled bed as a LAMMPS data file (with velocities)
};

struct BenchmarkResult {
  std::int64_t particles = 0;
  int threads = 0;
  std::string thread_binding;  // OpenMP's proc_bind policy (OMP_PROC_BIND): "false", "close", "spread", ...
  double settle_wall_s = 0;
  double timed_wall_s = 0;
  double timed_cpu_s = 0;            // CPU time of all threads in the timed part (robust to a busy machine)
  std::int64_t timed_steps = 0;
  double particle_steps_per_s = 0;
  double contacts_per_particle = 0;  // particle-particle (counted at both ends) plus particle-wall
  BenchmarkMemory memory;            // the process's peak, the timed steps' peak, the state's arrays by part
  std::int64_t neighbor_rebuilds = 0;
  double bed_height_m = 0;           // highest particle top after settling
};

BenchmarkResult run_settled_bed_benchmark(const BenchmarkOptions& options);

// The figures as `key: value` lines (particle_steps_per_s first), for people and for scripts.
std::string format_benchmark(const BenchmarkResult& r);

}  // namespace rollsim::app
