#include "app/run_driver.h"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <optional>

#include "app/bond_segment_output.h"
#include "app/checkpoint.h"
#include "app/machine_stage.h"
#include "app/measure_stage.h"
#include "app/particle_snapshot_output.h"
#include "app/progress_bar.h"
#include "app/run_summary.h"
#include "app/schedule.h"
#include "app/stop_request.h"
#include "app/wall_surface_output.h"
#include "app/synced_file.h"
#include "app/scene_compiler.h"
#include "app/scene_plan.h"
#include "calibration/sweeps/summary_lookup.h"
#include "dem/blowup_monitor.h"
#include "dem/energy.h"
#include "dem/io/run_file_resume.h"
#include "dem/io/state_file.h"
#include "dem/io/hdf5_run_writer.h"
#include "dem/io/state_file.h"
#include "dem/io/xdmf_writer.h"
#include "dem/simulation.h"
#include "rollsim_version.h"
#include "support/atomic_file.h"

namespace rollsim::app {

namespace fs = std::filesystem;
using nlohmann::json;

// --- the run ------------------------------------------------------------------------------------

SceneSpec load_scene(const fs::path& scene_file, std::span<const std::string> overrides) {
  YamlDocument document = YamlDocument::from_file(scene_file);
  document.apply_overrides(overrides);
  SceneSpec spec = read_scene(document);
  // the scene as run: with overrides or a materials file, the tree that was read (values included)
  if (!overrides.empty() || !spec.materials_file.empty()) spec.scene_text = document.dump();
  return spec;
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const std::vector<std::string> kWallColumns{"time_s",       "force_x_N",    "force_y_N",    "force_z_N",
                                            "torque_x_N_m", "torque_y_N_m", "torque_z_N_m", "position_x_m",
                                            "position_y_m", "position_z_m"};
const std::vector<std::string> kEnergyColumns{"time_s",          "kinetic_J",        "translational_J",
                                              "rotational_J",    "gravitational_J",  "normal_elastic_J",
                                              "tangential_elastic_J", "bond_elastic_J",   "total_J"};

}  // namespace

namespace {

// What the run loop needs beyond the scene: where it writes, how it checks, what it resumes.
struct RunContext {
  fs::path dir;             // the run's output folder (checkpoints go to dir/checkpoint)
  json identity;            // scene file, overrides, scene text, threads: stored with every checkpoint
  double rayleigh_time_s = 0.0;
  const json* resumed = nullptr;  // run_loop.json of the checkpoint resumed from, or null
};

// The stepping loop with its output: snapshots, series, stop criterion, per-wall tail means, blow-up
// checks and checkpoints.
class RunLoop {
 public:
  RunLoop(const SceneSpec& spec, dem::Simulation& sim, dem::io::Hdf5RunWriter& writer, const RunContext& context)
      : spec_(spec),
        sim_(sim),
        writer_(writer),
        context_(context),
        fields_(spec.output.fields),
        walls_(spec.output.walls ? WallSurfaceOutput(sim.model(), spec.output.wall_chord_m) : WallSurfaceOutput()),
        wall_sums_(6 * sim.model().walls.size()),
        monitor_(spec.checks, context.rayleigh_time_s),
        snapshots_(spec.output.snapshot_interval_s),
        series_(spec.output.series_interval_s),
        checks_(spec.time.stop_when ? std::optional<double>(spec.time.stop_when->check_every_s) : std::nullopt),
        checkpoints_(spec.output.checkpoint_interval_s) {}

  // Whether stop_when's released_by_wall (if any) touches no particle now (a lifted baffle has let go of the soil).
  bool released(const dem::State& state) const {
    if (released_by_wall_ < 0) return true;
    const auto& c = state.wall_contacts;
    for (std::size_t e = 0; e < c.size(); ++e)
      if (c.wall[e] == released_by_wall_ && c.touching[e]) return false;
    return true;
  }

  // Whether the particles have come to rest by stop_when's measure: the kinetic energy, the RMS speed, or the speed
  // of the free particles' centre of mass (those held fixed, inv_mass 0, left out).
  bool at_rest(const dem::State& state) const {
    const StopWhenSpec& stop = *spec_.time.stop_when;
    const dem::Particles& p = state.particles;
    switch (stop.measure) {
      case StopWhenSpec::Measure::KineticEnergy:
        return dem::kinetic_energy(state) < stop.below;
      case StopWhenSpec::Measure::BulkSpeed: {
        const auto bulk = dem::free_mass_mean(p, p.velocity);
        return bulk && bulk->norm() < stop.below;
      }
      case StopWhenSpec::Measure::RmsSpeed:
        break;
    }
    double mass = 0.0, mv2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      mass += p.mass[i];
      mv2 += p.mass[i] * p.velocity[i].squaredNorm();
    }
    return mass > 0 && std::sqrt(mv2 / mass) < stop.below;
  }

  void run() {
    const double dt = sim_.model().time_step_s;
    if (spec_.time.stop_when && !spec_.time.stop_when->released_by_wall.empty()) {
      const auto& walls = sim_.model().walls;  // read_scene checked that the name is one of them
      const auto it = std::find_if(walls.begin(), walls.end(),
                                   [&](const dem::Wall& w) { return w.name == spec_.time.stop_when->released_by_wall; });
      released_by_wall_ = static_cast<std::int32_t>(it - walls.begin());
    }
    const TimeSpec& time = spec_.time;
    const double end_time = time.duration_s ? *time.duration_s : time.stop_when->max_time_s;
    max_steps_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(end_time / dt - 1e-9)));
    stop_reason_ = time.duration_s ? "duration" : "max_time";
    t0_ = std::chrono::steady_clock::now();
    last_checkpoint_wall_ = t0_;
    if (context_.resumed) {
      restore(*context_.resumed);
      if (finished_) {  // a checkpoint of the machine's pass: the bed's stage had ended
        stepping_wall_s_ = stepping_wall_s_before_;
        return;
      }
    } else {
      write_snapshot();
      write_series();
    }
    ProgressBar bar(std::cerr, sim_.state().step, max_steps_, static_cast<double>(max_steps_) * dt,
                    progress_options_for_stderr());
    std::vector<double> row(6 * sim_.model().walls.size());
    while (sim_.state().step < max_steps_) {
      try {
        sim_.step();
      } catch (const dem::SimulationError& e) {  // left the domain (or NaN), found at a neighbour rebuild
        const auto b = monitor_.check(sim_.model(), sim_.state());  // the same story in the monitor's words
        blow_up(b ? b->message : std::string(e.what()) + "; " + monitor_.likely_cause(sim_.model()));
      }
      const auto& state = sim_.state();
      if (state.step % monitor_.limits().check_every_steps == 0) {
        if (const auto b = monitor_.check(sim_.model(), state)) blow_up(b->message);
        last_good_ = state.particles;
        last_good_time_s_ = state.time_s;
        last_good_step_ = state.step;
      }
      for (std::size_t w = 0; w < state.walls.size(); ++w) {
        for (int c = 0; c < 3; ++c) {
          row[6 * w + static_cast<std::size_t>(c)] = state.walls[w].force[c];
          row[6 * w + 3 + static_cast<std::size_t>(c)] = state.walls[w].torque[c];
        }
      }
      wall_sums_.add(row);
      const double t = state.time_s;
      if (series_.due(t, dt)) write_series();
      if (snapshots_.due(t, dt)) write_snapshot();
      if (checks_.due(t, dt)) {
        // at rest at this check; a stop once it has been at every check for hold_s
        if (t >= time.stop_when->min_time_s - 0.5 * dt && released(state) && at_rest(state)) {
          if (at_rest_since_s_ < 0) at_rest_since_s_ = t;
        } else {
          at_rest_since_s_ = -1.0;
        }
        if (at_rest_since_s_ >= 0 && t - at_rest_since_s_ >= time.stop_when->hold_s - 0.5 * dt) {
          stop_reason_ = time.stop_when->stop_reason();
          break;
        }
      }
      const int stop_signal = StopRequest::signal();
      if (checkpoints_.due(t, dt) || wall_clock_checkpoint_due() || stop_signal != 0) write_checkpoint();
      if (stop_signal != 0) {
        bar.finish(state.step, t);
        throw RunInterrupted(fmt::format("stopped by signal {} at t = {:.6g} s (step {}) with a checkpoint in {}; "
                                         "go on with: rollsim run --resume {}",
                                         stop_signal, t, state.step, (context_.dir / "checkpoint").string(),
                                         context_.dir.string()),
                             stop_signal);
      }
      bar.update(state.step, t);
    }
    if (last_series_step_ != sim_.state().step) write_series();
    if (last_snapshot_step_ != sim_.state().step) write_snapshot();
    bar.finish(sim_.state().step, sim_.state().time_s);
    stepping_wall_s_ = stepping_wall_s_before_ + seconds_since(t0_);
    finished_ = true;
  }

  // After run(): the loop's state as its stage ended, for the checkpoints of the machine's pass
  // (run_loop.json's "bed"); restored from it, run() does nothing more.
  json finished_state() const {
    json j = saved();
    j["finished"] = true;
    j["stop_reason"] = stop_reason_;
    j["stepping_wall_time_s"] = stepping_wall_s_;
    return j;
  }
  // The run's checkpoint schedule and wall clock, which the machine's pass goes on with.
  std::int64_t next_checkpoint() const { return checkpoints_.next(); }
  std::chrono::steady_clock::time_point last_checkpoint_wall() const { return last_checkpoint_wall_; }

  // The run's figures for summary.json (keys documented in docs/output-format.md).
  void fill_summary(json& s) const {
    const auto& state = sim_.state();
    const auto& p = state.particles;
    const double n = static_cast<double>(p.size());
    s["steps"] = state.step;
    s["simulated_time_s"] = state.time_s;
    s["stop_reason"] = stop_reason_;
    s["stepping_wall_time_s"] = stepping_wall_s_;
    s["particle_steps_per_s"] = stepping_wall_s_ > 0 ? n * static_cast<double>(state.step) / stepping_wall_s_ : 0.0;
    const dem::EnergyBreakdown energy = dem::compute_energy(sim_.model(), state);
    s["kinetic_energy_J"] = energy.kinetic_J();
    s["energy"] = energy_json(energy);
    s["neighbor_rebuilds"] = sim_.neighbors().stats().rebuilds;
    s["particles_removed_outside"] = sim_.neighbors().stats().removed;  // domain.outside: remove
    s["contacts_per_particle"] =
        n > 0 ? (2.0 * static_cast<double>(state.pairs.touching_count()) +
                 static_cast<double>(state.wall_contacts.touching_count())) / n
              : 0.0;
    dem::Vec3 lo = dem::Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (std::size_t i = 0; i < p.size(); ++i) {
      lo = lo.cwiseMin(p.position[i] - dem::Vec3::Constant(p.radius[i]));
      hi = hi.cwiseMax(p.position[i] + dem::Vec3::Constant(p.radius[i]));
    }
    s["particle_bounds"] = {{"lo_m", xyz(lo)}, {"hi_m", xyz(hi)}};

    // The last 10 % of the steps, to within 1/1024 of the run (StepBinnedMean).
    std::int64_t first = 0;
    const auto mean = wall_sums_.mean_from(static_cast<std::int64_t>(std::floor(0.9 * static_cast<double>(state.step))), &first);
    const double dt = sim_.model().time_step_s;
    s["mean_window"] = {{"from_s", static_cast<double>(first) * dt},
                        {"to_s", state.time_s},
                        {"steps", wall_sums_.rows() - first}};
    json walls = json::object();
    for (std::size_t w = 0; w < state.walls.size(); ++w) {
      const auto& ws = state.walls[w];
      const dem::Vec3 mean_force(mean[6 * w], mean[6 * w + 1], mean[6 * w + 2]);
      const dem::Vec3 mean_torque(mean[6 * w + 3], mean[6 * w + 4], mean[6 * w + 5]);
      walls[sim_.model().walls[w].name] = wall_json(ws, mean_force, mean_torque);
    }
    s["walls"] = walls;
    s["snapshots"] = writer_.snapshot_count();
  }

 private:
  bool wall_clock_checkpoint_due() const {
    const auto& minutes = spec_.output.checkpoint_wall_minutes;
    return minutes && seconds_since(last_checkpoint_wall_) >= 60.0 * *minutes;
  }

  // The run loop's own state, with the identity of the run, as run_loop.json (app/checkpoint.h).
  json saved() const {
    json j = context_.identity;
    j["format"] = "rollsim-checkpoint 1";
    j["step"] = sim_.state().step;
    j["time_s"] = sim_.state().time_s;
    j["time_origin_s"] = sim_.time_origin_s();
    j["time_origin_step"] = sim_.time_origin_step();
    j["schedules"] = {{"snapshots", snapshots_.next()}, {"series", series_.next()}, {"stop_checks", checks_.next()},
                      {"checkpoints", checkpoints_.next()}};
    j["last_snapshot_step"] = last_snapshot_step_;
    j["at_rest_since_s"] = at_rest_since_s_;
    j["last_series_step"] = last_series_step_;
    j["wall_sums"] = wall_sums_.saved();
    json rows = json::object();
    rows["energy"] = series_rows_;
    for (const auto& wall : sim_.model().walls) rows["wall_" + wall.name] = series_rows_;
    j["run_file"] = {{"snapshots", writer_.snapshot_count()}, {"series_rows", rows}};
    j["stepping_wall_time_s"] = stepping_wall_s_before_ + seconds_since(t0_);
    j["blowup"] = {{"last_kinetic_J", monitor_.last_kinetic_energy_J()}, {"last_check_step", monitor_.last_check_step()}};
    // the walls' wrench of the last step (the state file keeps their poses): summary.json reports it
    json wrenches = json::array();
    for (const auto& w : sim_.state().walls) wrenches.push_back({xyz(w.force), xyz(w.torque)});
    j["wall_wrenches"] = wrenches;
    return j;
  }

  void restore(const json& j) {
    finished_ = j.value("finished", false);
    if (finished_) stop_reason_ = j.at("stop_reason").get<std::string>();
    snapshots_.restore(j.at("schedules").at("snapshots").get<std::int64_t>());
    series_.restore(j.at("schedules").at("series").get<std::int64_t>());
    checks_.restore(j.at("schedules").at("stop_checks").get<std::int64_t>());
    checkpoints_.restore(j.at("schedules").at("checkpoints").get<std::int64_t>());
    last_snapshot_step_ = j.at("last_snapshot_step").get<std::int64_t>();
    at_rest_since_s_ = j.value("at_rest_since_s", -1.0);  // a checkpoint from before hold_s: not at rest yet
    last_series_step_ = j.at("last_series_step").get<std::int64_t>();
    series_rows_ = j.at("run_file").at("series_rows").at("energy").get<std::int64_t>();
    wall_sums_.restore(j.at("wall_sums"));
    stepping_wall_s_before_ = j.at("stepping_wall_time_s").get<double>();
    monitor_.restore(j.at("blowup").at("last_kinetic_J").get<double>(), j.at("blowup").at("last_check_step").get<std::int64_t>());
    const json& wrenches = j.at("wall_wrenches");
    auto& walls = sim_.state().walls;
    if (wrenches.size() != walls.size()) throw std::invalid_argument("checkpoint: wall count differs from the scene's");
    const auto vec = [](const json& a) { return dem::Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()); };
    for (std::size_t w = 0; w < walls.size(); ++w) {
      walls[w].force = vec(wrenches[w].at(0));
      walls[w].torque = vec(wrenches[w].at(1));
    }
  }

  void write_checkpoint() {
    writer_.flush();  // run.h5 holds every row and snapshot the checkpoint counts
    rollsim::app::write_checkpoint(context_.dir, sim_, saved());
    last_checkpoint_wall_ = std::chrono::steady_clock::now();
  }

  // Stops the run: the last good particles (of the last check that passed) go to run.h5 as its last snapshot
  // when they are newer than the last one written, then SimulationError with the message.
  [[noreturn]] void blow_up(const std::string& message) {
    std::string saved_note;
    if (last_good_step_ > last_snapshot_step_) {
      write_snapshot(last_good_, last_good_time_s_, last_good_step_);
      saved_note = fmt::format(" The last good state (t = {:.6g} s, step {}) is the last snapshot in run.h5.",
                               last_good_time_s_, last_good_step_);
    } else if (last_snapshot_step_ >= 0) {
      saved_note = fmt::format(" The last snapshot in run.h5 is of step {}.", last_snapshot_step_);
    }
    writer_.flush();
    throw dem::SimulationError(message + "." + saved_note);
  }

  void write_snapshot() {
    const dem::State& s = sim_.state();
    write_snapshot(s.particles, s.time_s, s.step, spec_.output.bonds ? bond_segments_.at(s.bonds) : nullptr);
  }

  // bonds: null for a copy of the particles kept apart from the state (the last good one of a blow-up)
  void write_snapshot(const dem::Particles& p, double time_s, std::int64_t step,
                      const dem::io::BondSegmentsView* bonds = nullptr) {
    write_particle_snapshot(writer_, p, time_s, step, fields_, walls_.at(sim_.state().walls), bonds);
    last_snapshot_step_ = step;
  }

  void write_series() {
    const auto& state = sim_.state();
    const bool first = last_series_step_ < 0;
    for (std::size_t w = 0; w < state.walls.size(); ++w) {
      const auto& ws = state.walls[w];
      const double values[] = {state.time_s,    ws.force.x(),    ws.force.y(),    ws.force.z(),    ws.torque.x(),
                               ws.torque.y(),   ws.torque.z(),   ws.position.x(), ws.position.y(), ws.position.z()};
      writer_.append_series_row("wall_" + sim_.model().walls[w].name,
                                first ? std::span<const std::string>(kWallColumns) : std::span<const std::string>(),
                                values);
    }
    const dem::EnergyBreakdown e = dem::compute_energy(sim_.model(), state);
    const double values[] = {state.time_s,    e.kinetic_J(),      e.translational_J,      e.rotational_J,
                             e.gravitational_J, e.normal_elastic_J, e.tangential_elastic_J, e.bond_elastic_J, e.total_J()};
    writer_.append_series_row("energy", first ? std::span<const std::string>(kEnergyColumns) : std::span<const std::string>(),
                              values);
    last_series_step_ = state.step;
    ++series_rows_;
  }

  const SceneSpec& spec_;
  dem::Simulation& sim_;
  dem::io::Hdf5RunWriter& writer_;
  const RunContext& context_;
  SnapshotFields fields_;
  WallSurfaceOutput walls_;
  BondSegmentOutput bond_segments_;
  StepBinnedMean wall_sums_;
  dem::BlowUpMonitor monitor_;
  Schedule snapshots_, series_, checks_, checkpoints_;
  std::int64_t max_steps_ = 0;
  std::int32_t released_by_wall_ = -1;  // stop_when.released_by_wall's index in the model's walls; -1: none
  std::int64_t last_snapshot_step_ = -1, last_series_step_ = -1;
  double at_rest_since_s_ = -1.0;  // stop_when: the first check of the current stretch at rest (s), -1 when moving
  std::int64_t series_rows_ = 0;  // rows of each series written (one per write_series)
  std::string stop_reason_;
  bool finished_ = false;  // run() has ended the bed's stage
  double stepping_wall_s_ = 0.0;
  double stepping_wall_s_before_ = 0.0;  // stepping time of the run before the checkpoint resumed from
  std::chrono::steady_clock::time_point t0_, last_checkpoint_wall_;
  dem::Particles last_good_;  // the particles at the last blow-up check that passed
  double last_good_time_s_ = 0.0;
  std::int64_t last_good_step_ = -1;
};

// output.state_file: the final state for later runs to start from (a `state_file` particle source), written
// only once the run has ended well, as NAME.partial renamed to NAME so that no reader sees half a file.
void write_final_state(const fs::path& dir, const SceneSpec& spec, const dem::State& state,
                       const dem::io::RunMetadata& metadata, json& files) {
  if (spec.output.state_file.empty()) return;
  const fs::path file = dir / spec.output.state_file, partial = file.string() + ".partial";
  try {
    dem::io::write_state_file(partial, state, metadata);
  } catch (...) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw;
  }
  if (const std::string why = support::try_replace_file(partial, file); !why.empty()) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw dem::io::OutputError(file, why);
  }
  spdlog::info("final state: {} ({} spheres, {} bonds, {} rigid clumps)", file.string(), state.particles.size(),
               state.bonds.size(), state.clumps.size());
  files["state"] = spec.output.state_file;
}

std::string joined(std::span<const std::string> items, std::string_view separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : std::string(separator)) + item;
  return out;
}

}  // namespace

namespace {

// The checkpoint of a run to resume, with the options it started with (scene file, overrides, threads).
struct Resume {
  fs::path checkpoint;
  json run_loop;
  // A checkpoint of the machine's pass: the bed loop's state is run_loop["bed"] and the bed's files are
  // bed_state.h5 and bed_neighbor_lists.bin (app/checkpoint.h).
  bool in_pass() const { return run_loop.value("stage", "") == "machine_pass"; }
  const json& bed_loop() const { return in_pass() ? run_loop.at("bed") : run_loop; }
};

Resume find_resume(const RunOptions& options) {
  Resume r;
  r.checkpoint = find_checkpoint(options.resume_dir);
  r.run_loop = read_checkpoint_run_loop(r.checkpoint);
  return r;
}

}  // namespace

RunResult run_scene(const RunOptions& given) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOptions options = given;
  std::optional<Resume> resume;
  if (!options.resume_dir.empty()) {
    resume = find_resume(options);
    const json& j = resume->run_loop;
    options.scene_file = j.at("scene_file").get<std::string>();
    options.overrides = j.at("overrides").get<std::vector<std::string>>();
    options.output_dir = options.resume_dir;
    const int saved_threads = j.at("threads").get<int>();
    if (options.threads > 0 && options.threads != saved_threads)
      spdlog::info("resuming with {} threads, the run started with {}: the bits are the same, since no result "
                   "depends on the thread count (docs/architecture.md)", options.threads, saved_threads);
    if (options.threads <= 0) options.threads = saved_threads;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  // Everything that can be refused is refused before the output folder exists.
  const SceneSpec spec = load_scene(options.scene_file, options.overrides);
  if (resume && spec.scene_text != resume->run_loop.at("scene_text").get<std::string>())
    throw SceneError(options.scene_file.string(), 0, 0, "",
                     "the scene changed since the run in " + options.resume_dir.string() +
                         " started; a resumed run must be the same run (start a new one, or put the scene back)");
  ScenePlan plan = plan_scene(spec);  // every refusal before anything is written (app/scene_plan.h)
  CompiledScene& compiled = plan.compiled;
  const std::optional<coupling::MachinePassSettings>& pass = plan.pass;
  const dem::TimeStepLimits limits = compiled.limits;
  const std::string law = dem::describe(compiled.model.law);
  if (resume && resume->in_pass() && !pass)
    throw dem::io::InputError(resume->checkpoint / "run_loop.json", 0, "a checkpoint of a machine's pass, the scene has no machine");
  if (resume)
    compiled.state = resume->in_pass() ? read_checkpoint_bed_state(resume->checkpoint) : read_checkpoint_state(resume->checkpoint);
  dem::Simulation sim(std::move(compiled.model), std::move(compiled.state));
  if (resume) {
    sim.read_neighbor_lists(resume->in_pass() ? checkpoint_bed_neighbor_lists(resume->checkpoint)
                                              : checkpoint_neighbor_lists(resume->checkpoint));
    sim.set_time_origin(resume->bed_loop().at("time_origin_s").get<double>(),
                        resume->bed_loop().at("time_origin_step").get<std::int64_t>());
    spdlog::info("resuming {} from its checkpoint at t = {:.6g} s (step {}){}", options.resume_dir.string(),
                 resume->run_loop.at("time_s").get<double>(), resume->run_loop.at("step").get<std::int64_t>(),
                 resume->in_pass() ? ", in the machine's pass" : "");
  }
  const double setup_wall_s = seconds_since(t0);
  const double dt = sim.model().time_step_s;
  if (!spec.materials_file.empty()) spdlog::info("materials and interactions from {}", spec.materials_file);
  for (const auto& pair : spec.interactions)
    for (const auto& unused : pair.unused_from_materials_file) spdlog::info("not used by this scene's law: {}", unused);
  spdlog::info("scene '{}': {} particles, {} walls, dt = {:.4g} s ({:.3f} of the Rayleigh time {:.4g} s), {} threads",
               spec.name, sim.state().particles.size(), sim.model().walls.size(), dt, dt / limits.rayleigh_time_s,
               limits.rayleigh_time_s, threads);

  RunResult result;
  result.output_dir = options.output_dir.empty() ? fs::path("out") / spec.name : options.output_dir;
  const fs::path& dir = result.output_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw dem::io::OutputError(dir, "cannot create the output folder: " + ec.message());
  fs::remove(dir / "summary.json", ec);  // a rerun in the same folder must not leave the old one behind
  if (!resume) {  // nor the checkpoints of an earlier run: a later --resume would go on with that one
    for (const char* name : {"checkpoint", "checkpoint.new", "checkpoint.old"}) fs::remove_all(dir / name, ec);
    fs::remove(dir / "run.h5.before_resume", ec);
  }
  if (!spec.output.state_file.empty()) fs::remove(dir / spec.output.state_file, ec);  // nor the old state

  dem::io::RunMetadata metadata;
  metadata.scene_text = spec.scene_text;
  metadata.version = ROLLSIM_VERSION;
  metadata.seed = spec.seed;
  metadata.extra = {{"scene_name", spec.name},
                    {"scene_file", options.scene_file.string()},
                    {"overrides", joined(options.overrides, "\n")},
                    {"threads", std::to_string(threads)},
                    {"time_step_s", fmt::format("{}", dt)},
                    {"rayleigh_time_s", fmt::format("{}", limits.rayleigh_time_s)},
                    {"contact_law", law}};
  dem::io::Hdf5RunWriterOptions file_options;
  file_options.vertex_index = true;  // ParaView draws the particles as cells (dem/io/hdf5_run_writer.h)
  dem::io::Hdf5RunWriter writer = [&] {
    if (!resume) return dem::io::Hdf5RunWriter(dir / "run.h5", metadata, file_options);
    const json& file = resume->run_loop.at("run_file");
    return dem::io::resume_run_file(dir / "run.h5", file.at("snapshots").get<std::size_t>(),
                                    file.at("series_rows").get<std::map<std::string, std::size_t>>(), file_options);
  }();

  RunContext context;
  context.dir = dir;
  std::error_code abs_ec;
  const fs::path scene_abs = fs::absolute(options.scene_file, abs_ec);
  context.identity = {{"scene_file", (abs_ec ? options.scene_file : scene_abs).string()},
                      {"overrides", options.overrides},
                      {"scene_text", spec.scene_text},
                      {"threads", threads}};
  context.rayleigh_time_s = limits.rayleigh_time_s;
  if (resume) context.resumed = &resume->bed_loop();
  RunLoop loop(spec, sim, writer, context);
  json machine, lab;
  dem::State after_pass;
  {
    // SIGINT/SIGTERM write a checkpoint and stop, in the bed's stepping and in the machine's pass
    const StopRequest stop_request;
    loop.run();
    if (pass) {
      PassCheckpointing checkpointing;
      checkpointing.run_loop = context.identity;
      checkpointing.bed_loop = loop.finished_state();
      checkpointing.next_interval = loop.next_checkpoint();
      checkpointing.last_wall = loop.last_checkpoint_wall();
      if (resume && resume->in_pass()) {
        checkpointing.resumed = &resume->run_loop;
        checkpointing.resumed_checkpoint = resume->checkpoint;
      }
      machine = run_machine_stage(spec, *pass, sim, writer, dir, limits.rayleigh_time_s,
                                  &after_pass, &checkpointing);
    }
  }
  // after a machine's pass the bed the pass left is measured (with the bonds the pass did not break and its
  // contacts, the rollers' taken away); without one, the run's own state
  if (spec.measure) lab = run_measure_stage(*spec.measure, sim.model(), pass ? after_pass : sim.state(), dir);
  writer.close();

  json& s = result.summary;
  s["format"] = "rollsim-summary 1";
  s["scene"] = spec.name;
  if (!spec.materials_file.empty()) s["materials_file"] = spec.materials_file;
  s["scene_file"] = options.scene_file.string();
  s["overrides"] = options.overrides;
  s["version"] = ROLLSIM_VERSION;
  s["seed"] = spec.seed;
  s["threads"] = threads;
  s["particles"] = sim.state().particles.size();
  s["time_step_s"] = dt;
  s["rayleigh_time_s"] = limits.rayleigh_time_s;
  s["time_step_rayleigh_fraction"] = dt / limits.rayleigh_time_s;
  s["time_step_stable_bound_s"] = limits.stable_bound_s;
  s["time_step_bound_set_by"] = limits.bound_set_by;
  s["contact_law"] = law;
  s["setup_wall_time_s"] = setup_wall_s;
  loop.fill_summary(s);
  if (pass) s["machine"] = machine;
  if (!lab.is_null()) s["lab"] = lab;
  s["files"] = {{"hdf5", "run.h5"}, {"xdmf", dem::io::xdmf_path_for("run.h5").string()}};
  // the run's final state: after a machine's pass the bed the pass left (the finished seedbed, for `rollsim measure`
  // or a second pass), else the bed's
  write_final_state(dir, spec, pass ? after_pass : sim.state(), metadata, s["files"]);
  s["wall_time_s"] = seconds_since(t0);
  write_file_atomically(dir / "summary.json", s.dump(2) + "\n");
  return result;
}

}  // namespace rollsim::app
