#include "app/scene_benchmark.h"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <chrono>

#include "app/run_driver.h"
#include "app/scene_compiler.h"
#include "dem/io/state_file.h"
#include "dem/simulation.h"

namespace rollsim::app {

namespace {

rusage usage_now() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage;
}
double cpu_s(const rusage& u) {
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

SceneBenchmarkResult run_scene_benchmark(const SceneBenchmarkOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const SceneSpec spec = load_scene(o.scene, o.overrides);
  CompiledScene compiled = compile(spec);
  if (!o.from_state.empty()) {
    // the saved particles, bonds, clumps and contact histories in this scene's model, at the saved time (its moving
    // walls where they were then: a baffle at its t = 0 pose would stand inside a pile that ran out)
    dem::State saved = dem::io::read_state_file(o.from_state);
    saved.walls.clear();
    compiled.state = std::move(saved);
  }
  dem::Simulation sim(std::move(compiled.model), std::move(compiled.state));
  SceneBenchmarkResult r;
  r.memory.start_stepping();  // the scene's reading and its state file apart: the stepping's own peak
  sim.advance(o.warmup_steps);
  r.scene_name = spec.name;
  r.threads = omp_get_max_threads();
  r.time_step_s = sim.model().time_step_s;
  sim.set_profile(&r.profile);
  const double cpu0 = cpu_s(usage_now());
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t particle_steps = 0;
  for (std::int64_t k = 0; k < o.timed_steps; ++k) {
    sim.step();
    particle_steps += static_cast<std::int64_t>(sim.state().particles.size());
  }
  r.timed_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const rusage end = usage_now();
  r.timed_cpu_s = cpu_s(end) - cpu0;
  sim.set_profile(nullptr);
  const dem::State& s = sim.state();
  r.particles = static_cast<std::int64_t>(s.particles.size());
  r.particle_steps_per_s = static_cast<double>(particle_steps) / r.timed_wall_s;
  std::int64_t touching = 0, wall_touching = 0;
  for (const auto t : s.pairs.touching) touching += t != 0;
  for (std::size_t k = 0; k < s.wall_contacts.size(); ++k) wall_touching += s.wall_contacts.touching[k] != 0;
  const double n = std::max<double>(1.0, static_cast<double>(r.particles));
  r.contacts_per_particle = static_cast<double>(2 * touching + wall_touching) / n;
  r.listed_pairs_per_particle = static_cast<double>(s.pairs.partner.size()) / n;
  r.bonds = static_cast<std::int64_t>(s.bonds.size());
  r.clumps = static_cast<std::int64_t>(s.clumps.size());
  r.memory.finish(s);
  return r;
}

std::string format_scene_benchmark(const SceneBenchmarkResult& r) {
  const dem::StepProfile& p = r.profile;
  std::string out = fmt::format(
      "particle_steps_per_s: {:.4g}\n"
      "particle_steps_per_s_per_thread: {:.4g}\n"
      "scene: {}\n"
      "threads: {}\n"
      "particles: {}\n"
      "time_step_s: {:.4g}\n"
      "timed_steps: {}\n"
      "timed_wall_s: {:.6g}\n"
      "timed_cpu_s: {:.6g}\n"
      "contacts_per_particle: {:.3f}\n"
      "listed_pairs_per_particle: {:.3f}\n"
      "bonds: {}\n"
      "clumps: {}\n"
      "neighbor_rebuilds_timed: {}\n"
      "steps_per_neighbor_rebuild: {:.1f}\n",
      r.particle_steps_per_s, r.particle_steps_per_s / r.threads, r.scene_name, r.threads, r.particles, r.time_step_s,
      p.steps, r.timed_wall_s, r.timed_cpu_s, r.contacts_per_particle, r.listed_pairs_per_particle, r.bonds, r.clumps,
      p.neighbor_rebuilds, p.neighbor_rebuilds > 0 ? static_cast<double>(p.steps) / static_cast<double>(p.neighbor_rebuilds) : 0.0);
  out += r.memory.lines();
  const double total = p.total_s() > 0 ? p.total_s() : 1.0;
  auto part = [&](const char* name, double seconds) {
    out += fmt::format("time_{}_s: {:.4g} ({:.1f} %)\n", name, seconds, 100.0 * seconds / total);
  };
  part("kick_drift", p.kick_drift_s);
  part("clump_kick_drift", p.clump_kick_drift_s);
  part("walls", p.walls_s);
  part("neighbor", p.neighbor_s);
  part("contacts", p.contacts_s);
  part("bonds", p.bonds_s);
  part("clump_forces", p.clump_forces_s);
  return out;
}

}  // namespace rollsim::app
