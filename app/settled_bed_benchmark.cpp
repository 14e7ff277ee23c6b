#include "app/settled_bed_benchmark.h"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <chrono>

#include "dem/io/lammps_data_reader.h"
#include "dem/io/lammps_data_writer.h"
#include "dem/simulation.h"

namespace rollsim::app {

namespace {

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

BenchmarkResult run_settled_bed_benchmark(const BenchmarkOptions& o) {
  using namespace rollsim::dem;
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const io::LammpsSphereData data = io::read_lammps_sphere_data(o.init_file);

  // The deck: E = 3.312e6 Pa (G = 1.2 MPa, nu = 0.38), e = 0.45, mu = 0.32, mu_r = 0.10 (cdt), walls of
  // the same material at x = 0, Lx, y = 0, Ly and z = 0, gravity 9.81 m/s^2 along -z.
  Model model;
  model.materials = {Material{"soil", 2680.0, 1.2e6, 0.38}};
  model.interactions = InteractionTable(1);
  model.interactions.set(0, 0, PairProperties{0.45, 0.32, 0.10, 0.0});
  // the deck's `rolling_friction cdt`: LIGGGHTS' form of the constant directional torque (dem/contact/contact_law.h)
  model.law.rolling_convention = RollingConvention::Liggghts;
  model.gravity = Vec3(0, 0, -9.81);
  model.time_step_s = 1e-4;
  model.skin_m = 0.001;  // as the LIGGGHTS deck's `neighbor 0.001 bin`
  model.domain_lo = data.box_lo_m;
  model.domain_hi = data.box_hi_m;
  auto plane = [&](const char* name, const Vec3& point, const Vec3& normal) {
    Wall w;
    w.name = name;
    w.shape = geometry::InfinitePlane(point, normal);
    w.material = 0;
    model.walls.push_back(w);
  };
  const Vec3 hi = data.box_hi_m, lo = data.box_lo_m;
  plane("x_lo", lo, Vec3::UnitX());
  plane("x_hi", hi, -Vec3::UnitX());
  plane("y_lo", lo, Vec3::UnitY());
  plane("y_hi", hi, -Vec3::UnitY());
  plane("floor", lo, Vec3::UnitZ());
  model.finalize();

  State state;
  state.particles.reserve(data.size());
  for (size_t i = 0; i < data.size(); ++i) {
    state.particles.add(data.id[i], data.position_m[i], 0.5 * data.diameter_m[i], data.density_kg_m3[i], 0);
    state.particles.velocity.back() = data.velocity_m_s[i];
    state.particles.angular_velocity.back() = data.angular_velocity_rad_s[i];
  }

  BenchmarkResult r;
  r.particles = static_cast<std::int64_t>(data.size());
  r.threads = omp_get_max_threads();
  // Pinned threads keep their blocks' particles in their own core's cache (OMP_PROC_BIND=close OMP_PLACES=cores;
  // Open MPI binds LIGGGHTS' ranks to cores by default): printed, since it moves the two-thread figure.
  switch (omp_get_proc_bind()) {
    case omp_proc_bind_false: r.thread_binding = "false"; break;
    case omp_proc_bind_true: r.thread_binding = "true"; break;
    case omp_proc_bind_close: r.thread_binding = "close"; break;
    case omp_proc_bind_spread: r.thread_binding = "spread"; break;
    default: r.thread_binding = "primary"; break;  // omp_proc_bind_primary (master before OpenMP 5.1)
  }

  Simulation sim(model, std::move(state));
  auto t0 = std::chrono::steady_clock::now();
  sim.advance(o.settle_steps);
  r.settle_wall_s = seconds_since(t0);
  if (!o.write_settled.empty())
    io::write_lammps_sphere_data(o.write_settled, sim.state().particles, data.box_lo_m, data.box_hi_m,
                                 "rollsim settled bed from " + o.init_file.filename().string());

  // The timed part continues the settled state at the benchmark step.
  Model timed_model = sim.model();
  timed_model.time_step_s = 1e-5;
  Simulation timed(std::move(timed_model), std::move(sim.state()));
  r.memory.start_stepping();
  timed.advance(o.warmup_steps);
  const auto rebuilds_before = timed.neighbors().stats().rebuilds;
  t0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_s();
  timed.advance(o.timed_steps);
  r.timed_wall_s = seconds_since(t0);
  r.timed_cpu_s = process_cpu_s() - cpu0;
  r.timed_steps = o.timed_steps;
  r.neighbor_rebuilds = timed.neighbors().stats().rebuilds - rebuilds_before;
  r.particle_steps_per_s = static_cast<double>(r.particles) * static_cast<double>(o.timed_steps) / r.timed_wall_s;

  const auto& s = timed.state();
  const size_t wall_touching = s.wall_contacts.touching_count();
  r.contacts_per_particle =
      (2.0 * static_cast<double>(s.pairs.touching_count()) + static_cast<double>(wall_touching)) /
      static_cast<double>(r.particles);
  for (size_t i = 0; i < s.particles.size(); ++i)
    r.bed_height_m = std::max(r.bed_height_m, s.particles.position[i].z() + s.particles.radius[i]);
  r.memory.finish(s);
  return r;
}

std::string format_benchmark(const BenchmarkResult& r) {
  return fmt::format(
      "particle_steps_per_s: {:.4g}\n"
      "particle_steps_per_s_per_thread: {:.4g}\n"
      "threads: {}\n"
      "thread_binding: {}\n"
      "particles: {}\n"
      "contacts_per_particle: {:.3f}\n"
      "timed_wall_s: {:.3f}\n"
      "timed_cpu_s: {:.3f}\n"
      "particle_steps_per_cpu_s: {:.4g}\n"
      "settle_wall_s: {:.3f}\n"
      "neighbor_rebuilds_timed: {}\n"
      "bed_height_m: {:.4f}\n",
      r.particle_steps_per_s, r.particle_steps_per_s / r.threads, r.threads, r.thread_binding, r.particles, r.contacts_per_particle,
      r.timed_wall_s, r.timed_cpu_s,
      static_cast<double>(r.particles) * static_cast<double>(r.timed_steps) / r.timed_cpu_s, r.settle_wall_s, r.neighbor_rebuilds, r.bed_height_m) +
         r.memory.lines();
}

}  // namespace rollsim::app
