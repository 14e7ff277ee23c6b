// `rollsim run` end to end through the real executable: the tiny scene (40 spheres falling freely for
// 4 ms, 40 steps of 0.1 ms) writes run.h5 with the snapshots and series it asks for, run.xdmf, and a
// summary.json with its documented keys; the free fall is checked against v = g t; --set overrides
// change the run; the kinetic-energy stop criterion stops a settling bed.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "dem/io/hdf5_run_reader.h"
#include "tests/app/rollsim_cli.h"
#include "tests/app/tiny_scene.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class RunCommand : public ::testing::Test {
 protected:
  RunCommand() { write_lid_stl(dir_ / "lid.stl"); }

  // Runs the scene into dir_/out_name and returns its summary.json.
  json run(const std::string& scene, const std::string& out_name, const std::vector<std::string>& extra = {}) {
    write_text(dir_ / "scene.yaml", scene);
    std::vector<std::string> args{"run", "scene.yaml", "-o", out_name};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_rollsim(args, dir_.path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    last_output_ = r.output;
    const fs::path summary = dir_ / out_name / "summary.json";
    if (!fs::exists(summary)) {
      ADD_FAILURE() << "no summary.json; output:\n" << r.output;
      return json::object();
    }
    return json::parse(read_text(summary));
  }

  ScratchDir dir_;
  std::string last_output_;
};

constexpr double kGravity = 9.81;
const double kSphereMass = 4.0 / 3.0 * std::numbers::pi * 0.005 * 0.005 * 0.005 * 2680.0;  // kg

TEST_F(RunCommand, WritesSnapshotsSeriesXdmfAndSummary) {
  const json s = run(tiny_scene(), "out");
  const fs::path h5 = dir_ / "out" / "run.h5";

  // Snapshots at 0, 1, 2, 3 and 4 ms, with every standard field.
  ASSERT_EQ(dem::io::snapshot_count(h5), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const auto snap = dem::io::read_particle_snapshot(h5, k);
    EXPECT_EQ(snap.step, static_cast<std::int64_t>(10 * k));
    EXPECT_NEAR(snap.time_s, 1e-3 * static_cast<double>(k), 1e-12);
    EXPECT_EQ(snap.count, 40u);
    EXPECT_EQ(snap.position_m.size(), 120u);
    EXPECT_EQ(snap.velocity_m_s.size(), 120u);
    EXPECT_EQ(snap.angular_velocity_rad_s.size(), 120u);
    EXPECT_EQ(snap.force_N.size(), 120u);
    EXPECT_EQ(snap.radius_m.size(), 40u);
    EXPECT_EQ(snap.id.size(), 40u);
    EXPECT_EQ(snap.material.size(), 40u);
    EXPECT_EQ(snap.body.size(), 40u);
    // Free fall (no sphere touches anything in 4 ms): velocity Verlet gives v = -g t exactly and the
    // force is the weight.
    for (std::size_t i = 0; i < snap.count; ++i) {
      EXPECT_NEAR(snap.velocity_m_s[3 * i + 2], -kGravity * snap.time_s, 1e-12);
      EXPECT_NEAR(snap.force_N[3 * i + 2], -kGravity * kSphereMass, 1e-12);
      EXPECT_EQ(snap.material[i], 0);  // soil, the first material
      EXPECT_EQ(snap.body[i], -1);
    }
  }

  // A row every 0.5 ms from 0 to 4 ms in the energy series and in each wall's.
  EXPECT_EQ(dem::io::series_names(h5), (std::vector<std::string>{"energy", "wall_box", "wall_lid"}));
  const auto energy = dem::io::read_series(h5, "energy");
  ASSERT_EQ(energy.row_count(), 9u);
  EXPECT_EQ(energy.columns.at(0), "time_s");
  EXPECT_EQ(energy.columns.at(1), "kinetic_J");
  const auto box = dem::io::read_series(h5, "wall_box");
  ASSERT_EQ(box.row_count(), 9u);
  EXPECT_EQ(box.columns, (std::vector<std::string>{"time_s", "force_x_N", "force_y_N", "force_z_N", "torque_x_N_m",
                                                   "torque_y_N_m", "torque_z_N_m", "position_x_m", "position_y_m",
                                                   "position_z_m"}));
  for (std::size_t row = 0; row < 9; ++row) {
    EXPECT_NEAR(box.at(row, 0), 5e-4 * static_cast<double>(row), 1e-12);
    EXPECT_EQ(box.at(row, 3), 0.0);  // nothing touches the walls
    EXPECT_NEAR(box.at(row, 9), 0.035, 1e-15);
    const double t = energy.at(row, 0);
    EXPECT_NEAR(energy.at(row, 1), 40 * 0.5 * kSphereMass * kGravity * kGravity * t * t, 1e-12);
  }

  // The metadata and the sidecar.
  const auto metadata = dem::io::read_run_metadata(h5);
  EXPECT_EQ(metadata.seed, 5u);
  EXPECT_EQ(metadata.scene_text, tiny_scene());  // the file itself when nothing is overridden
  const std::string xdmf = read_text(dir_ / "out" / "run.xdmf");
  EXPECT_NE(xdmf.find("run.h5:/snapshots/000004/position"), std::string::npos);
  EXPECT_NE(xdmf.find("Name=\"angular_velocity\""), std::string::npos);

  // summary.json: the documented keys (docs/output-format.md).
  for (const char* key : {"format", "scene", "scene_file", "overrides", "version", "seed", "threads", "particles",
                          "steps", "simulated_time_s", "wall_time_s", "setup_wall_time_s", "stepping_wall_time_s",
                          "time_step_s", "rayleigh_time_s", "time_step_rayleigh_fraction", "contact_law",
                          "stop_reason", "kinetic_energy_J", "energy", "walls", "mean_window", "neighbor_rebuilds",
                          "contacts_per_particle", "particle_steps_per_s", "particle_bounds", "snapshots", "files"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["format"], "rollsim-summary 1");
  EXPECT_EQ(s["scene"], "tiny");
  EXPECT_EQ(s["seed"], 5);
  EXPECT_EQ(s["particles"], 40);
  EXPECT_EQ(s["steps"], 40);
  EXPECT_EQ(s["threads"], 1);
  EXPECT_EQ(s["snapshots"], 5);
  EXPECT_EQ(s["stop_reason"], "duration");
  EXPECT_NEAR(s["simulated_time_s"].get<double>(), 0.004, 1e-12);
  EXPECT_EQ(s["time_step_s"], 1e-4);
  EXPECT_NEAR(s["rayleigh_time_s"].get<double>(), 7.909e-4, 1e-6);  // pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
  EXPECT_NEAR(s["kinetic_energy_J"].get<double>(), 40 * 0.5 * kSphereMass * std::pow(kGravity * 0.004, 2), 1e-12);
  EXPECT_EQ(s["contacts_per_particle"], 0.0);
  EXPECT_GT(s["particle_steps_per_s"].get<double>(), 0.0);
  for (const char* wall : {"box", "lid"})
    for (const char* key : {"force_N", "torque_N_m", "mean_force_N", "mean_torque_N_m", "position_m"})
      EXPECT_EQ(s["walls"][wall][key].size(), 3u) << wall << "." << key;
  EXPECT_EQ(s["mean_window"]["steps"], 4);  // the last 10 % of 40 steps
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json.partial"));
}

TEST_F(RunCommand, SetOverridesChangeTheRun) {
  const json base = run(tiny_scene(), "base");
  const json other = run(tiny_scene(), "other", {"--set", "seed=99", "--set", "time.duration_s=0.002"});
  EXPECT_EQ(other["seed"], 99);
  EXPECT_EQ(other["steps"], 20);
  EXPECT_EQ(other["overrides"], (json{"seed=99", "time.duration_s=0.002"}));
  // The packing follows the seed (the fill's default seed is the scene's).
  const auto a = dem::io::read_particle_snapshot(dir_ / "base" / "run.h5", 0);
  const auto b = dem::io::read_particle_snapshot(dir_ / "other" / "run.h5", 0);
  EXPECT_NE(a.position_m, b.position_m);
  EXPECT_EQ(dem::io::snapshot_count(dir_ / "other" / "run.h5"), 3u);
  // The scene as run is stored with the overrides applied.
  const auto metadata = dem::io::read_run_metadata(dir_ / "other" / "run.h5");
  EXPECT_EQ(metadata.seed, 99u);
  EXPECT_NE(metadata.scene_text.find("seed: 99"), std::string::npos) << metadata.scene_text;
  EXPECT_NE(metadata.scene_text.find("duration_s: 0.002"), std::string::npos) << metadata.scene_text;
  // Same seed, same packing: the run is reproducible.
  const json again = run(tiny_scene(), "again");
  EXPECT_EQ(dem::io::read_particle_snapshot(dir_ / "again" / "run.h5", 4).position_m,
            dem::io::read_particle_snapshot(dir_ / "base" / "run.h5", 4).position_m);
  EXPECT_EQ(again["kinetic_energy_J"], base["kinetic_energy_J"]);
}

TEST_F(RunCommand, FieldsSubsetWritesOnlyThoseAndTheRequiredOnes) {
  run(tiny_scene(), "out", {"--set", "output.fields=[velocity]"});
  const auto snap = dem::io::read_particle_snapshot(dir_ / "out" / "run.h5", 1);
  EXPECT_EQ(snap.position_m.size(), 120u);
  EXPECT_EQ(snap.radius_m.size(), 40u);
  EXPECT_EQ(snap.id.size(), 40u);
  EXPECT_EQ(snap.velocity_m_s.size(), 120u);
  EXPECT_TRUE(snap.force_N.empty());
  EXPECT_TRUE(snap.angular_velocity_rad_s.empty());
  EXPECT_TRUE(snap.material.empty());
}

TEST_F(RunCommand, StopsWhenTheBedIsAtRest) {
  const json s = run(tiny_scene({{5, "  stop_when: {kinetic_energy_below_J: 1.0e-8, check_every_s: 0.005, "
                                     "min_time_s: 0.02, max_time_s: 2.0}"}}),
                     "out");
  EXPECT_EQ(s["stop_reason"], "kinetic_energy_below");
  const double t = s["simulated_time_s"].get<double>();
  EXPECT_GT(t, 0.1);   // the spheres fall 1 to 6 cm and bounce first
  EXPECT_LT(t, 2.0);
  EXPECT_LT(s["kinetic_energy_J"].get<double>(), 1.0e-8);
  // Checks are every 5 ms: the run stops on one.
  EXPECT_NEAR(std::remainder(t, 0.005), 0.0, 1e-9);
  // At rest in the box, the box carries the weight of the 40 spheres (the lid carries nothing), at the
  // end and on average over the last 10 % of the run.
  const double weight = 40 * kSphereMass * kGravity;
  EXPECT_NEAR(s["walls"]["box"]["force_N"][2].get<double>(), -weight, 0.01 * weight);
  EXPECT_NEAR(s["walls"]["box"]["mean_force_N"][2].get<double>(), -weight, 0.01 * weight);
  EXPECT_EQ(s["walls"]["lid"]["force_N"][2], 0.0);
  EXPECT_GT(s["contacts_per_particle"].get<double>(), 2.0);
}

// The size-free rest criterion: the spheres' RMS speed sqrt(sum m v^2 / sum m) below 1 mm/s, checked every 5 ms;
// the state it stopped in (the last snapshot) has it.
TEST_F(RunCommand, StopsWhenTheSpheresRmsSpeedIsBelowTheThreshold) {
  const json s = run(tiny_scene({{5, "  stop_when: {rms_speed_below_m_s: 0.001, check_every_s: 0.005, "
                                     "min_time_s: 0.02, max_time_s: 2.0}"}}),
                     "out");
  EXPECT_EQ(s["stop_reason"], "rms_speed_below");
  const double t = s["simulated_time_s"].get<double>();
  EXPECT_GT(t, 0.1);
  EXPECT_LT(t, 2.0);
  EXPECT_NEAR(std::remainder(t, 0.005), 0.0, 1e-9);
  // the last snapshot is the state it stopped in: equal spheres, so the RMS speed is sqrt(mean v^2)
  const auto file = dir_ / "out" / "run.h5";
  const auto last = dem::io::read_particle_snapshot(file, dem::io::snapshot_count(file) - 1);
  ASSERT_EQ(last.velocity_m_s.size(), 120u);
  double v2 = 0.0;
  for (const double v : last.velocity_m_s) v2 += v * v / 40.0;
  EXPECT_LT(std::sqrt(v2), 0.001);
  EXPECT_GT(std::sqrt(v2), 0.0);
  // with hold_s the spheres must stay below it at every check for 0.02 s: the stop comes at least that much later
  const json held = run(tiny_scene({{5, "  stop_when: {rms_speed_below_m_s: 0.001, check_every_s: 0.005, hold_s: 0.02, "
                                        "min_time_s: 0.02, max_time_s: 2.0}"}}),
                        "held");
  EXPECT_EQ(held["stop_reason"], "rms_speed_below");
  EXPECT_GE(held["simulated_time_s"].get<double>(), t + 0.02 - 1e-9);
  // exactly one of the two criteria
  write_text(dir_ / "both.yaml", tiny_scene({{5, "  stop_when: {rms_speed_below_m_s: 0.001, kinetic_energy_below_J: 1e-8, "
                                                 "max_time_s: 2.0}"}}));
  const CliResult r = run_rollsim({"run", "both.yaml", "-o", "both"}, dir_.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("rms_speed_below_m_s"), std::string::npos) << r.output;
}

// The sample's rest criterion: the speed of the free particles' centre of mass |sum m v| / sum m. Two equal spheres
// flying apart at 2 mm/s (no gravity, clear of the walls) have their centre of mass at rest: the bulk criterion stops
// at its first check after min_time_s and hold_s, where their RMS speed of 2 mm/s keeps the RMS one going to the end
// (as a few spheres ringing on their bonds keep a settled bonded clod's RMS speed up).
TEST_F(RunCommand, StopsWhenTheCentreOfMassIsAtRestWhateverTheSpheresDo) {
  write_text(dir_ / "two.data",
             "two spheres flying apart\n\n2 atoms\n1 atom types\n-0.01 0.06 xlo xhi\n-0.01 0.06 ylo yhi\n"
             "-0.01 0.08 zlo zhi\n\nAtoms # sphere\n\n1 1 0.01 2680 0.015 0.025 0.03\n2 1 0.01 2680 0.035 0.025 0.03\n"
             "\nVelocities\n\n1 -0.002 0 0 0 0 0\n2 0.002 0 0 0 0 0\n");
  auto scene = [](const std::string& criterion) {
    return tiny_scene({{2, "seed: 5\ngravity_m_s2: [0, 0, 0]"},
                       {5, "  stop_when: {" + criterion + ": 0.001, check_every_s: 0.005, min_time_s: 0.01, "
                               "hold_s: 0.01, max_time_s: 0.05}"},
                       {29, "  - lammps_data: {file: two.data, material: soil}"},
                       {30, ""}, {31, ""}, {32, ""}, {33, ""}, {34, ""}});
  };
  const json bulk = run(scene("bulk_speed_below_m_s"), "bulk");
  EXPECT_EQ(bulk["stop_reason"], "bulk_speed_below");
  EXPECT_NEAR(bulk["simulated_time_s"].get<double>(), 0.02, 1e-9);  // at rest from the check at 0.01 s, held 0.01 s
  const json rms = run(scene("rms_speed_below_m_s"), "rms");
  EXPECT_EQ(rms["stop_reason"], "max_time");
  EXPECT_NEAR(rms["simulated_time_s"].get<double>(), 0.05, 1e-9);
  // one criterion only
  write_text(dir_ / "both.yaml", tiny_scene({{5, "  stop_when: {bulk_speed_below_m_s: 0.001, rms_speed_below_m_s: 0.001, "
                                                 "max_time_s: 2.0}"}}));
  const CliResult r = run_rollsim({"run", "both.yaml", "-o", "both"}, dir_.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bulk_speed_below_m_s"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("both.yaml:5"), std::string::npos) << r.output;
}

TEST_F(RunCommand, StopsAtMaxTimeWhenNeverAtRest) {
  const json s = run(tiny_scene({{5, "  stop_when: {kinetic_energy_below_J: 1.0e-30, max_time_s: 0.003}"}}), "out");
  EXPECT_EQ(s["stop_reason"], "max_time");
  EXPECT_EQ(s["steps"], 30);
}

TEST_F(RunCommand, RerunInTheSameFolderReplacesTheSummary) {
  run(tiny_scene(), "out");
  const json second = run(tiny_scene(), "out", {"--set", "time.duration_s=0.001"});
  EXPECT_EQ(second["steps"], 10);
  EXPECT_EQ(dem::io::snapshot_count(dir_ / "out" / "run.h5"), 2u);  // run.h5 is rewritten, not appended to
}

TEST_F(RunCommand, RunThatFailsOnTheWayKeepsItsSnapshotsAndWritesNoSummary) {
  // Gravity upwards and no lid: the spheres leave the open box and then the domain (z > 0.08 m) after
  // about 0.09 s.
  write_text(dir_ / "scene.yaml",
             tiny_scene({{5, "  duration_s: 0.5\ngravity_m_s2: [0, 0, 9.81]"}, {24, ""}, {25, ""}, {26, ""}, {27, ""}}));
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out", "--set", "output.snapshot_interval_s=0.01"},
                                  dir_.path());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("left the domain"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
  EXPECT_GE(dem::io::snapshot_count(dir_ / "out" / "run.h5"), 5u);  // 0, 10, 20, ... ms until the failure
}

TEST_F(RunCommand, DefaultOutputFolderIsOutSceneName) {
  write_text(dir_ / "scene.yaml", tiny_scene());
  const CliResult r = run_rollsim({"run", "scene.yaml", "--threads", "1"}, dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "tiny" / "summary.json"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "tiny" / "run.xdmf"));
}

}  // namespace
}  // namespace rollsim::test
