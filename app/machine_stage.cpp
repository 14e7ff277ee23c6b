#include "app/machine_stage.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "app/checkpoint.h"
#include "app/particle_snapshot_output.h"
#include "app/pass_checkpoint.h"
#include "app/bond_segment_output.h"
#include "app/progress_bar.h"
#include "app/wall_surface_output.h"
#include "app/run_driver.h"
#include "app/schedule.h"
#include "app/stop_request.h"
#include "dem/beds/fragment_size_classes.h"
#include "dem/blowup_monitor.h"
#include "support/atomic_file.h"
#include "lab/lab_plots.h"

namespace rollsim::app {

namespace {

using nlohmann::json;

const std::vector<std::string> kBodyColumns{
    "time_s",      "x_m",           "y_m",         "z_m",         "sinkage_m",         "draft_N",
    "lateral_N",   "vertical_N",    "drive_torque_N_m", "drive_power_W", "spin_rad_s", "forward_speed_m_s",
    "slip",        "soil_power_W", "floor_load_N"};

}  // namespace

namespace {

// The stage's own state in a checkpoint (run_loop.json's "machine_stage"), next to the pass's ("pass").
struct StageState {
  std::int64_t done = 0;  // coupling steps
  double next_snapshot_s = INFINITY;
  std::int64_t last_snapshot_step = -1;
  std::int64_t next_checkpoint = 1;
  double last_kinetic_J = 0.0;
  std::int64_t last_check_step = -1;
};

json stage_json(const StageState& s) {
  return {{"coupling_steps", s.done},
          {"next_snapshot_s", exact(s.next_snapshot_s)},
          {"last_snapshot_step", s.last_snapshot_step},
          {"next_checkpoint", s.next_checkpoint},
          {"blowup", {{"last_kinetic_J", exact(s.last_kinetic_J)}, {"last_check_step", s.last_check_step}}}};
}

StageState stage_from(const json& j) {
  StageState s;
  s.done = j.at("coupling_steps").get<std::int64_t>();
  s.next_snapshot_s = exact_double(j.at("next_snapshot_s"));
  s.last_snapshot_step = j.at("last_snapshot_step").get<std::int64_t>();
  s.next_checkpoint = j.at("next_checkpoint").get<std::int64_t>();
  s.last_kinetic_J = exact_double(j.at("blowup").at("last_kinetic_J"));
  s.last_check_step = j.at("blowup").at("last_check_step").get<std::int64_t>();
  return s;
}

// The pass as it goes on from a checkpoint: its DEM state and neighbour lists, its own state.
std::unique_ptr<coupling::MachinePass> resumed_pass(const coupling::MachinePassSettings& settings, const dem::Simulation& bed,
                                                    const PassCheckpointing& checkpointing) {
  const std::filesystem::path file = checkpointing.resumed_checkpoint / "run_loop.json";
  coupling::MachinePassState saved;
  try {
    saved = pass_state_from_json(checkpointing.resumed->at("pass"));
  } catch (const std::exception& e) {
    throw dem::io::InputError(file, 0, e.what());
  }
  auto pass = std::make_unique<coupling::MachinePass>(bed.model(), read_checkpoint_state(checkpointing.resumed_checkpoint),
                                                      settings, saved);
  pass->cosim().dem().read_neighbor_lists(checkpoint_neighbor_lists(checkpointing.resumed_checkpoint));
  return pass;
}

}  // namespace

PlannedKeys planned_machine_keys(const coupling::MachinePassSettings& settings) {
  PlannedKeys out;
  add_keys(out, "machine", {"start_time_s", "duration_s", "coupling_steps", "substeps", "wall_time_s", "surface_z_m",
                            "placement_lift_m", "steady_from_s", "carried_weight_N"});
  if (settings.prescribed_depth)
    add_keys(out, "machine.prescribed_depth", {"depth_m", "lowering_s", "target_travel_m", "mean_holding_force_N"});
  if (settings.lower_onto_soil)
    add_keys(out, "machine.lower_onto_soil", {"speed_m_s", "hold_s", "released_at_s", "travel_at_release_m"});
  for (const auto& roller : settings.machine.rollers)  // the coupled bodies are the rollers (coupling/cosimulation.h)
    add_keys(out, "machine.bodies." + roller.name,
             {"mean_sinkage_m", "max_sinkage_m", "mean_draft_N", "mean_vertical_N", "mean_drive_torque_N_m",
              "mean_drive_power_W", "mean_slip", "mean_soil_power_W", "max_frequency_ratio", "max_added_mass_ratio",
              "bekker_compaction_resistance_N", "mean_floor_load_N", "floor_share"});
  for (const auto& line : settings.profiles)
    add_keys(out, "machine.profiles." + line.name, {"flatness_before_m", "flatness_after_m"});
  if (settings.settle_after_s > 0.0) add_keys(out, "machine", {"settled_after_pass_s", "kinetic_energy_after_settling_J"});
  add_keys(out, "machine.soil", {"bonds_before", "bonds_after", "bonds_broken"});
  for (std::string_view label : dem::FragmentSizeClasses::kLabels)
    add_keys(out, "machine.soil.size_classes." + std::string(label),
             {"count_before", "count_after", "mass_fraction_before", "mass_fraction_after"});
  return out;
}

json run_machine_stage(const SceneSpec& spec, const coupling::MachinePassSettings& settings, const dem::Simulation& bed,
                       dem::io::Hdf5RunWriter& writer, const std::filesystem::path& output_dir, double rayleigh_time_s,
                       dem::State* finished, const PassCheckpointing* checkpointing) {
  const double bed_time_s = bed.state().time_s;
  const double coupling_step_s = settings.coupling.substeps * bed.model().time_step_s;
  const auto steps = static_cast<std::int64_t>(std::llround(settings.duration_s / coupling_step_s));
  spdlog::info("machine '{}' passes over the bed for {} s: {} coupling steps of {} DEM steps ({:.4g} s)",
               settings.machine.name, settings.duration_s, steps, settings.coupling.substeps, coupling_step_s);

  const SnapshotFields fields(spec.output.fields);
  const std::optional<double> snapshot_interval = spec.output.snapshot_interval_s;
  StageState stage;
  // the run's snapshot schedule goes on: the next multiple of the interval after the bed's last snapshot
  stage.next_snapshot_s = snapshot_interval ? (std::floor(bed_time_s / *snapshot_interval + 1e-9) + 1) * *snapshot_interval
                                            : INFINITY;
  // the bed's checks go on through the pass, at whole coupling steps
  dem::BlowUpMonitor monitor(spec.checks, rayleigh_time_s);
  const std::int64_t check_every =
      std::max<std::int64_t>(1, (monitor.limits().check_every_steps + settings.coupling.substeps - 1) / settings.coupling.substeps);
  dem::Particles last_good = bed.state().particles;
  double last_good_time_s = bed.state().time_s;
  std::int64_t last_good_step = bed.state().step;
  Schedule checkpoints(spec.output.checkpoint_interval_s);
  auto last_checkpoint_wall = std::chrono::steady_clock::now();
  if (checkpointing) {
    checkpoints.restore(checkpointing->next_interval);
    last_checkpoint_wall = checkpointing->last_wall;
  }

  std::unique_ptr<coupling::MachinePass> pass;
  if (checkpointing && checkpointing->resumed) {
    pass = resumed_pass(settings, bed, *checkpointing);
    try {
      stage = stage_from(checkpointing->resumed->at("machine_stage"));
    } catch (const json::exception& e) {
      throw dem::io::InputError(checkpointing->resumed_checkpoint / "run_loop.json", 0,
                                std::string("damaged checkpoint: ") + e.what());
    }
    checkpoints.restore(stage.next_checkpoint);
    monitor.restore(stage.last_kinetic_J, stage.last_check_step);
    // the last good state is the checkpoint's when the checkpoint fell on a check, else not known
    const dem::State& state = pass->cosim().dem().state();
    last_good = state.particles;
    last_good_time_s = state.time_s;
    last_good_step = stage.done % check_every == 0 ? state.step : -1;
    spdlog::info("the machine's pass goes on from coupling step {} of {} (t = {:.6g} s of the pass)", stage.done, steps,
                 pass->cosim().time_s());
  } else {
    pass = std::make_unique<coupling::MachinePass>(bed.model(), bed.state(), settings);
  }

  ProgressBar bar(std::cerr, stage.done, steps, settings.duration_s, progress_options_for_stderr());
  // the scene's walls and the rollers (appended to the pass's DEM model) in every snapshot of the pass
  WallSurfaceOutput wall_surfaces =
      spec.output.walls ? WallSurfaceOutput(pass->cosim().dem().model(), spec.output.wall_chord_m) : WallSurfaceOutput();
  BondSegmentOutput bond_segments;
  auto surfaces = [&]() { return wall_surfaces.at(pass->cosim().dem().state().walls); };
  auto blow_up = [&](const std::string& message) {
    std::string note;
    if (last_good_step > stage.last_snapshot_step) {
      write_particle_snapshot(writer, last_good, last_good_time_s, last_good_step, fields, surfaces());
      note = fmt::format(" The last good state (t = {:.6g} s, step {}) is the last snapshot in run.h5.", last_good_time_s,
                         last_good_step);
    }
    writer.flush();
    bar.finish(stage.done, static_cast<double>(stage.done) * coupling_step_s);
    throw dem::SimulationError(fmt::format("during the machine's pass: {}.{}", message, note));
  };
  auto write_checkpoint_now = [&]() {
    stage.next_checkpoint = checkpoints.next();
    stage.last_kinetic_J = monitor.last_kinetic_energy_J();
    stage.last_check_step = monitor.last_check_step();
    const dem::Simulation& dem = pass->cosim().dem();
    json j = checkpointing->run_loop;
    j["format"] = "rollsim-checkpoint 1";
    j["stage"] = "machine_pass";
    j["step"] = dem.state().step;
    j["time_s"] = dem.state().time_s;
    j["bed"] = checkpointing->bed_loop;
    j["run_file"] = checkpointing->bed_loop.at("run_file");  // the bed's series rows; the pass adds snapshots
    j["run_file"]["snapshots"] = writer.snapshot_count();
    j["pass"] = pass_state_json(pass->save_state());
    j["machine_stage"] = stage_json(stage);
    writer.flush();  // run.h5 holds every snapshot the checkpoint counts
    write_checkpoint(output_dir, dem, j, &bed);
    last_checkpoint_wall = std::chrono::steady_clock::now();
  };

  while (!pass->done()) {
    try {
      pass->step();
    } catch (const dem::SimulationError& e) {  // left the domain or NaN, found by the DEM between two checks
      blow_up(fmt::format("{}; {}", e.what(), monitor.likely_cause(pass->cosim().dem().model())));
    }
    ++stage.done;
    const coupling::CoSimulation& cosim = pass->cosim();
    const dem::State& state = cosim.dem().state();
    if (stage.done % check_every == 0) {
      if (const auto b = monitor.check(cosim.dem().model(), state)) blow_up(b->message);
      last_good = state.particles;
      last_good_time_s = state.time_s;
      last_good_step = state.step;
    }
    if (state.time_s >= stage.next_snapshot_s - 0.5 * coupling_step_s) {
      write_particle_snapshot(writer, state, fields, surfaces(),
                              spec.output.bonds ? bond_segments.at(state.bonds) : nullptr);
      stage.last_snapshot_step = state.step;
      while (stage.next_snapshot_s <= state.time_s + 0.5 * coupling_step_s) stage.next_snapshot_s += *snapshot_interval;
    }
    if (checkpointing) {
      const int stop_signal = StopRequest::signal();
      const auto& minutes = spec.output.checkpoint_wall_minutes;
      const bool wall_due =
          minutes && std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_wall).count() >=
                         60.0 * *minutes;
      if (checkpoints.due(state.time_s, coupling_step_s) || wall_due || stop_signal != 0) write_checkpoint_now();
      if (stop_signal != 0) {
        bar.finish(stage.done, cosim.time_s());
        throw RunInterrupted(fmt::format("stopped by signal {} in the machine's pass at t = {:.6g} s (step {}, coupling "
                                         "step {} of {}) with a checkpoint in {}; go on with: rollsim run --resume {}",
                                         stop_signal, state.time_s, state.step, stage.done, steps,
                                         (output_dir / "checkpoint").string(), output_dir.string()),
                             stop_signal);
      }
    }
    bar.update(stage.done, cosim.time_s());
  }
  coupling::MachinePassResult r = pass->finish();
  bar.finish(stage.done, r.simulated_s);
  if (finished) *finished = r.final_bed;

  for (std::size_t c = 0; c < r.series.size(); ++c) {
    bool first = true;
    for (const coupling::BodySample& row : r.series[c]) {
      const double values[] = {row.time_s,        row.position_m.x(), row.position_m.y(),    row.position_m.z(),
                               row.sinkage_m,     row.draft_N,        row.lateral_N,         row.vertical_N,
                               row.drive_torque_N_m, row.drive_power_W, row.spin_rad_s,      row.forward_speed_m_s,
                               row.slip,          row.soil_power_W,   row.floor_load_N};
      writer.append_series_row("machine_" + r.body_names[c],
                               first ? std::span<const std::string>(kBodyColumns) : std::span<const std::string>(), values);
      first = false;
    }
  }
  r.write_csv(output_dir / "machine");
  for (std::size_t l = 0; l < r.before.size(); ++l) {
    const auto file = output_dir / "machine" / ("profile_" + settings.profiles[l].name + ".svg");
    try {  // written whole or not at all, as every plot and table of a run
      support::write_file_atomically(
          file, lab::surface_profile_svg(r.before[l].distance_m, r.before[l].height_m, r.after[l].height_m,
                                         fmt::format("{}: S_d {:.1f} mm before, {:.1f} mm after", settings.profiles[l].name,
                                                     1e3 * r.flatness_before_m[l], 1e3 * r.flatness_after_m[l])));
    } catch (const std::exception& e) {
      throw dem::io::OutputError(file, e.what());
    }
  }

  json out;
  out["machine"] = settings.machine.name;
  out["start_time_s"] = bed_time_s;
  out["duration_s"] = r.simulated_s;
  out["coupling_steps"] = r.coupling_steps;
  out["substeps"] = settings.coupling.substeps;
  out["wall_time_s"] = r.wall_s;
  out["surface_z_m"] = r.surface_z_m;
  out["placement_lift_m"] = r.placement_lift_m;
  out["steady_from_s"] = settings.steady_from_s;
  out["carried_weight_N"] = r.carried_weight_N;
  if (const auto& held = settings.prescribed_depth) {
    // what the linkage pushes down to hold the machine at the depth (negative: it holds the machine up)
    double vertical = 0.0;
    for (const coupling::BodySummary& b : r.summaries) vertical += b.mean_vertical_N;
    out["prescribed_depth"] = {{"roller", held->roller},
                               {"depth_m", held->depth_m},
                               {"lowering_s", held->lowering_s},
                               {"target_travel_m", r.hold_target_travel_m},
                               {"mean_holding_force_N", vertical - r.carried_weight_N}};
  }
  if (const auto& lower = settings.lower_onto_soil) {
    // when the soil had carried the machine for hold_s and it was let go (null: held to the end of the pass, the
    // soil never carried its weight: a pass to read with that in mind)
    const bool released = r.released_at_s >= 0.0;
    out["lower_onto_soil"] = {{"speed_m_s", lower->speed_m_s},
                              {"hold_s", lower->hold_s},
                              {"released_at_s", released ? json(r.released_at_s) : json(nullptr)},
                              {"travel_at_release_m", released ? json(r.travel_at_release_m) : json(nullptr)}};
    if (!released)
      spdlog::warn("the machine was never let go: the soil did not carry its {:.1f} N for {} s while it was lowered",
                   r.carried_weight_N, lower->hold_s);
  }
  if (settings.settle_after_s > 0.0) {
    out["settled_after_pass_s"] = r.settled_after_pass_s;
    out["kinetic_energy_after_settling_J"] = r.kinetic_energy_after_settling_J;
  }
  json bodies = json::object();
  for (const coupling::BodySummary& b : r.summaries)
    bodies[b.name] = {{"mean_sinkage_m", b.mean_sinkage_m},       {"max_sinkage_m", b.max_sinkage_m},
                      {"mean_draft_N", b.mean_draft_N},           {"mean_vertical_N", b.mean_vertical_N},
                      {"mean_drive_torque_N_m", b.mean_drive_torque_N_m}, {"mean_drive_power_W", b.mean_drive_power_W},
                      {"mean_slip", b.mean_slip},                 {"mean_soil_power_W", b.mean_soil_power_W},
                      {"max_frequency_ratio", b.max_frequency_ratio}, {"max_added_mass_ratio", b.max_added_mass_ratio},
                      {"bekker_compaction_resistance_N", b.bekker_compaction_resistance_N},
                      {"mean_floor_load_N", b.mean_floor_load_N}, {"floor_share", b.floor_share}};
  out["bodies"] = bodies;
  json profiles = json::object();
  for (std::size_t l = 0; l < settings.profiles.size(); ++l)
    profiles[settings.profiles[l].name] = {{"flatness_before_m", r.flatness_before_m[l]},
                                           {"flatness_after_m", r.flatness_after_m[l]}};
  out["profiles"] = profiles;
  // the clods the pass broke: the soil in Table 1's size classes before and after it (dem/beds/fragment_size_classes.h)
  const dem::FragmentSizeClasses before = dem::fragment_size_classes(bed.state().particles, bed.state().bonds);
  const dem::FragmentSizeClasses after = dem::fragment_size_classes(r.final_bed.particles, r.final_bed.bonds);
  json soil = {{"bonds_before", before.bonds}, {"bonds_after", after.bonds}, {"bonds_broken", before.bonds - after.bonds}};
  for (std::size_t c = 0; c < dem::FragmentSizeClasses::kLabels.size(); ++c)
    soil["size_classes"][std::string(dem::FragmentSizeClasses::kLabels[c])] = {
        {"count_before", before.count[c]}, {"count_after", after.count[c]},
        {"mass_fraction_before", before.mass_fraction[c]}, {"mass_fraction_after", after.mass_fraction[c]}};
  out["soil"] = soil;
  if (before.bonds > 0)
    spdlog::info("the pass broke {} of {} bonds; pieces of 110 mm and more {} -> {}, of 70 to 109 mm {} -> {}",
                 before.bonds - after.bonds, before.bonds, before.count[4], after.count[4], before.count[3], after.count[3]);
  out["files"] = {{"directory", "machine"}, {"summary", "machine/machine_summary.csv"}, {"profiles", "machine/profiles.csv"}};
  return out;
}

}  // namespace rollsim::app
