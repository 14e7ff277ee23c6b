#pragma once
// The second stage of a scene with a `machine:` section: once the bed has settled, the machine's pass
// over it (coupling::run_machine_pass) with its own progress bar. Particle snapshots go on into the
// run's run.h5 at output.snapshot_interval_s on the run's clock; the per-body series go into run.h5 as
// series machine_<body> and, with the pin-board profiles and the summary, as CSV files in DIR/machine/,
// with a plot of each profile before and after (profile_<line>.svg). The pass writes checkpoints as the bed's
// stage does, and `rollsim run --resume` goes on from them.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/planned_key.h"
#include "app/scene_spec.h"
#include "coupling/machine_pass.h"
#include "dem/io/hdf5_run_writer.h"
#include "dem/simulation.h"

namespace rollsim::app {

// Checkpoints through the pass (docs/robustness.md, app/checkpoint.h): at the coupling steps where the run's
// checkpoint schedule (output.checkpoint_interval_s on the run's clock, going on from the bed's stage) or
// output.checkpoint_wall_minutes falls due, and on SIGINT/SIGTERM (app/stop_request.h), which then stop the
// run with RunInterrupted.
struct PassCheckpointing {
  nlohmann::json run_loop;                            // run_loop.json's identity of the run
  nlohmann::json bed_loop;                            // the bed loop's state as its stage ended
  std::int64_t next_interval = 1;                     // the next multiple of checkpoint_interval_s due
  std::chrono::steady_clock::time_point last_wall{};  // when the last checkpoint was written
  // A checkpoint of the pass to go on from (its run_loop.json and folder), or null: a new pass.
  const nlohmann::json* resumed = nullptr;
  std::filesystem::path resumed_checkpoint;
};

// Returns the pass's figures for summary.json's "machine" (docs/output-format.md) and, when asked, the bed as
// the pass left it in *finished (for the measure stage). The scene's `checks` watch the pass as they watch
// the bed (dem/blowup_monitor.h), every check_every_steps DEM steps rounded up to whole coupling steps: a
// blow-up writes the last good state as run.h5's last snapshot and throws dem::SimulationError saying which
// particle, where, when and the likely cause. Throws what the pass throws (coupling::StabilityError,
// std::invalid_argument when no soil is under a roller or the probe); what was written before stays in run.h5.
// With `checkpointing` the pass writes checkpoints (and goes on from one); without, it writes none.
// The numbers run_machine_stage writes under summary.json's "machine", known from the settings alone.
PlannedKeys planned_machine_keys(const coupling::MachinePassSettings& settings);

nlohmann::json run_machine_stage(const SceneSpec& spec, const coupling::MachinePassSettings& settings,
                                 const dem::Simulation& bed, dem::io::Hdf5RunWriter& writer,
                                 const std::filesystem::path& output_dir, double rayleigh_time_s,
                                 dem::State* finished = nullptr, const PassCheckpointing* checkpointing = nullptr);

}  // namespace rollsim::app
