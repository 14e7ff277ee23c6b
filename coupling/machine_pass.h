#pragma once
// A pass of the machine over a settled bed, start to finish: the surface profile before, the machine
// placed on the surface, the co-simulation for the pass with per-body series, the profile after and a
// summary. What a scene's `machine:` section asks for (docs/coupling.md, "The machine section of a
// scene"); the run driver calls run_machine_pass once the bed has settled.
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/cosimulation.h"
#include "coupling/floor_load.h"
#include "coupling/machine_file.h"
#include "coupling/surface_profile.h"

namespace rollsim::coupling {

// One row of a coupled body's series, after a coupling step.
struct BodySample {
  double time_s = 0.0;            // since the pass began
  Vec3 position_m = Vec3::Zero(); // centre of mass
  double sinkage_m = 0.0;         // the bed's surface before the pass minus the body's lowest point
  double draft_N = 0.0;           // soil force against the travel (-F_x)
  double lateral_N = 0.0;         // F_y
  double vertical_N = 0.0;        // F_z, upward on the body
  double drive_torque_N_m = 0.0;  // motor torque on the roller about its axis (0 free-rolling)
  double drive_power_W = 0.0;     // torque x joint speed
  double spin_rad_s = 0.0;        // joint speed, positive rolling forward
  double forward_speed_m_s = 0.0; // of the centre of mass
  double slip = 0.0;              // (w r - v) / max(|w r|, |v|): > 0 driven faster than it rolls, < 0 skidding
  double soil_power_W = 0.0;      // rate of work the body did on the soil
  // the load on the bin's floor under the body's plan (the x-y box of its surface, grown by the largest sphere's
  // radius) minus the load there with the bed at rest before the pass (coupling/floor_load.h): the part of
  // vertical_N the floor carries directly below the body
  double floor_load_N = 0.0;
};

struct BodySummary {
  std::string name;
  double mean_sinkage_m = 0, max_sinkage_m = 0, mean_draft_N = 0, mean_vertical_N = 0, mean_drive_torque_N_m = 0,
         mean_drive_power_W = 0, mean_slip = 0, mean_soil_power_W = 0;
  double max_frequency_ratio = 0, max_added_mass_ratio = 0;  // stability figures, worst over the pass
  // Bekker's compaction resistance of a rigid roller beside the draft, N: R_c = W 3 sqrt(z / D) / ((3 - n)(n + 1)),
  // W the mean vertical force, z the mean sinkage (0 if negative), D the roller's largest diameter, n the soil's
  // sinkage exponent (MachinePassSettings::bekker_sinkage_exponent)
  double bekker_compaction_resistance_N = 0;
  // the floor under the body: its mean added load, N, and that as a share of mean_vertical_N (0 when that is not > 0)
  double mean_floor_load_N = 0, floor_share = 0;
};

struct ProfileLine {
  std::string name;
  Vec3 start_m = Vec3::Zero(), end_m = Vec3::Zero();  // horizontal; z is ignored
};

struct MachinePassSettings {
  MachineDefinition machine;
  // Hitch pivot at t = 0: x and y as given; z so that the lowest roller point is clearance_m above the
  // bed surface (the mean pin height under the rollers) unless pivot_z_m is given.
  Vec3 pivot_m = Vec3::Zero();
  std::optional<double> pivot_z_m;
  double clearance_m = 0.002;
  // mean_surface: the lowest roller point clearance_m above the mean pin height under the rollers (a level bed);
  // clear_of_soil: and then raised until no sphere under a roller reaches within clearance_m of its surface (a
  // rough bed, clods standing out: placed at the mean, a roller would start inside them). The sinkage is measured
  // from the mean surface either way.
  enum class PlaceOn { mean_surface, clear_of_soil };
  PlaceOn place_on = PlaceOn::mean_surface;
  // the sinkage exponent n of Bekker's pressure-sinkage law p = k z^n for the terramechanics estimate of each roller's
  // compaction resistance (BodySummary); the paper gives none: 1 is a pressure growing linearly with sinkage
  double bekker_sinkage_exponent = 1.0;
  // after the pass the bed steps on without the machine (the scene's own walls) for this long, s, before the pin
  // board reads it and it is handed on (the soil the roller threw lands; the finished seedbed is read at rest)
  double settle_after_s = 0.0;
  // The machine held at a prescribed depth instead of floating (kinematic, as the paper's EDEM run moved its rollers):
  // the hitch lowered at a steady speed over lowering_s until the named roller's lowest point is depth_m below the
  // bed's surface (surface_z_m), then held there with the frame level (mbd::HitchHold). The rollers' vertical forces
  // are then what that depth takes; less the machine's weight, what the linkage must push to hold it there.
  struct PrescribedDepth {
    std::string roller;
    double depth_m = 0.0;
    double lowering_s = 0.0;
  };
  std::optional<PrescribedDepth> prescribed_depth;
  // The machine lowered onto the soil, then let float (instead of falling from where it was placed): the hitch held
  // (frame level) and lowered at speed_m_s until the soil has carried the machine's weight (the rollers' vertical
  // forces together at least carried_weight_N) at every coupling step for hold_s, then let go (Machine::release_hold).
  // Placed clear of a rough bed's clods, a machine let fall plunges: on the field bed 69 to 108 mm at 0.2 to 0.3 s,
  // with 725 N on a pressure roller that carries 436 N on average (docs/field-run.md), and the pass's steady window
  // still holds the end of it. Not with prescribed_depth.
  struct LowerOntoSoil {
    double speed_m_s = 0.1;
    double hold_s = 0.005;
  };
  std::optional<LowerOntoSoil> lower_onto_soil;
  double duration_s = 1.0;
  CouplingSettings coupling;
  double series_interval_s = 0.005;  // a row at the first coupling step at or past each multiple
  double steady_from_s = 0.0;        // the summary averages from here on (the tractor at speed)
  std::vector<ProfileLine> profiles; // read before and after the pass
  double profile_pitch_m = 0.01, pin_radius_m = 0.005;
  mbd::WorldSettings world;          // gravity; the time step is the coupling's
};

struct MachinePassResult {
  std::vector<std::string> body_names;
  std::vector<std::vector<BodySample>> series;  // per coupled body
  std::vector<BodySummary> summaries;
  double surface_z_m = 0.0;                     // the reference surface of the sinkage
  double placement_lift_m = 0.0;                // how far clear_of_soil raised the machine above the mean surface
  double carried_weight_N = 0.0;                // what the soil carries of the machine: slider, frame and rollers
  double hold_target_travel_m = 0.0;            // with prescribed_depth: the hitch's travel from its start, m
  // with lower_onto_soil: when the machine was let go (s since the pass began; negative: never, it was held to the
  // end) and the hitch's travel from its start then (m, negative: down)
  double released_at_s = -1.0, travel_at_release_m = 0.0;
  std::vector<SurfaceProfile> before, after;    // per settings.profiles entry
  std::vector<double> flatness_before_m, flatness_after_m;
  double simulated_s = 0.0, wall_s = 0.0;
  std::int64_t coupling_steps = 0;
  // the bed as the pass left it (after settle_after_s without the machine), with its bonds (those the pass broke are
  // gone), its pairs' contact histories and its contacts with the scene's own walls: the rollers' walls and contacts
  // left out, so the state fits the scene's model (a penetrometer after the pass, the run's state file)
  dem::State final_bed;
  double settled_after_pass_s = 0.0, kinetic_energy_after_settling_J = 0.0;  // J; with settle_after_s only

  // <dir>/body_<name>.csv (one row per sample, a header naming each column with its unit),
  // <dir>/profiles.csv (line, distance, height before, height after) and <dir>/machine_summary.csv.
  void write_csv(const std::filesystem::path& dir) const;
};

// The pass loop's own state between two coupling steps, for a checkpoint (MachinePass::save_state): with the
// DEM state of the co-simulation (a checkpoint's state file and neighbour lists) it is all a pass needs to
// go on bit for bit.
struct MachinePassState {
  double surface_z_m = 0.0;                     // the reference surface of the sinkage, read at the start
  double pivot_z_m = 0.0;                       // the hitch pivot's height the machine was placed at
  std::vector<SurfaceProfile> before;           // the profiles before the pass
  std::vector<double> flatness_before_m;
  std::vector<std::vector<BodySample>> series;  // the rows so far, per coupled body
  FloorLoad floor_at_rest;                      // the bin's floor under the bed before the pass
  double next_row_s = 0.0;                      // when the next row is due
  std::int64_t coupling_steps = 0;
  // lower_onto_soil: since when the soil has carried the weight (negative: not now), when the machine was let go and
  // its hitch's travel then (negative time: not yet)
  double carried_since_s = -1.0, released_at_s = -1.0, travel_at_release_m = 0.0;
  double wall_s = 0.0;                          // wall time of the pass so far
  CoSimulationState cosim;
};

// A pass, a coupling step at a time: a new one over a settled bed, or one going on from a saved state.
class MachinePass {
 public:
  // Places the machine on the bed's surface and reads the profiles before. Throws std::invalid_argument
  // for bad settings or no soil under a roller.
  MachinePass(dem::Model model, dem::State settled, const MachinePassSettings& settings);
  // Goes on from `saved` with the co-simulation's DEM state as it was (the rollers' walls included); the
  // caller then reads the DEM's neighbour lists into cosim().dem(). Throws what CoSimulation::restore_state
  // throws.
  MachinePass(dem::Model model, dem::State pass_state, const MachinePassSettings& settings, const MachinePassState& saved);
  MachinePass(const MachinePass&) = delete;
  MachinePass& operator=(const MachinePass&) = delete;

  bool done() const;
  void step();  // one coupling step, and a series row when one is due
  const CoSimulation& cosim() const { return *cosim_; }
  CoSimulation& cosim() { return *cosim_; }
  MachinePassState save_state() const;
  // The bed settled without the machine (settle_after_s), the profiles after, the summaries and the final bed.
  MachinePassResult finish();

 private:
  void start(dem::Model model, dem::State state);  // the machine at pivot_z_m_ and the co-simulation
  void sample();
  void release_when_carried();  // lower_onto_soil: lets the machine go once the soil has carried it for hold_s
  double wall_s() const;

  MachinePassSettings settings_;
  std::chrono::steady_clock::time_point wall0_;
  double wall_before_s_ = 0.0;
  double pivot_z_m_ = 0.0;
  BuiltMachine built_;
  // the scene's model without the machine: its walls come first in the pass's DEM model, the rollers after; the bed
  // settles in it after the pass
  dem::Model scene_model_;
  FloorLoad floor_at_rest_;     // the reference of each row's floor_load_N
  double floor_margin_m_ = 0.0;  // the largest sphere's radius: how far the floor under a body reaches past its plan
  std::unique_ptr<CoSimulation> cosim_;
  MachinePassResult out_;
  double next_row_s_ = 0.0;
  double carried_since_s_ = -1.0;  // lower_onto_soil, MachinePassState
};

// A whole pass: MachinePass from start to finish.
// progress(fraction done in [0, 1]) after every coupling step; after_step(cosim) then too, for output
// at the coupling's pace (particle snapshots, the rollers' walls).
using PassObserver = std::function<void(const CoSimulation&)>;
MachinePassResult run_machine_pass(dem::Model model, dem::State settled, const MachinePassSettings& settings,
                                   const std::function<void(double)>& progress = {}, const PassObserver& after_step = {});

}  // namespace rollsim::coupling
