// `rollsim run` with a scene's `machine:` section: a reduced copy of scenes/seedbed_finishing.yaml (a
// 0.7 x 0.12 m bed of 4000 JKR spheres, the machine file's device with its cone halved and an 80 mm slice
// of the pressure roller) settles its bed, runs the pass and writes every output; and the machine
// section's errors refuse the run before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "dem/io/hdf5_run_reader.h"
#include "tests/app/reduced_seedbed_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

TEST(MachineScene, ReducedSeedbedFinishingRunsFromTheCommandLineAndWritesEveryOutput) {
  ScratchDir dir;
  // and a penetrometer into the pressed bed after the pass, 20 mm deep
  write_text(dir / "scene.yaml",
             reduced_seedbed_scene({{36, "measure: {penetrometer: {at_m: [0.1, 0.06], material: steel, speed_m_s: 0.05, depth_m: 0.02}}"}}));
  const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto out = dir / "out";
  const auto summary = nlohmann::json::parse(read_text(out / "summary.json"));
  const auto& m = summary.at("machine");
  EXPECT_NEAR(m.at("start_time_s").get<double>(), 0.25, 1e-3);
  EXPECT_NEAR(m.at("duration_s").get<double>(), 0.25, 1.6e-3);  // whole coupling steps of 10 DEM steps
  const auto& pressure = m.at("bodies").at("pressure_roller");
  const double sinkage = pressure.at("mean_sinkage_m").get<double>();
  const double surface = m.at("surface_z_m").get<double>();
  std::printf("surface %.4f m; pressure roller: sinkage %.4f m, vertical %.2f N, power %.2f W, slip %.3f; wall %.1f s\n",
              surface, sinkage, pressure.at("mean_vertical_N").get<double>(),
              pressure.at("mean_drive_power_W").get<double>(), pressure.at("mean_slip").get<double>(),
              summary.at("wall_time_s").get<double>());
  EXPECT_GT(sinkage, 0.0);
  EXPECT_LT(sinkage, surface);  // into the bed, not through its floor
  EXPECT_GT(pressure.at("mean_vertical_N").get<double>(), 0.0);
  EXPECT_GT(pressure.at("mean_drive_power_W").get<double>(), 0.0);  // driven at 290 r/min
  EXPECT_GT(pressure.at("mean_slip").get<double>(), 0.5);           // 1.97 m/s at the rim against <= 0.47 m/s
  EXPECT_EQ(m.at("bodies").at("forming_cone_roller").at("mean_drive_torque_N_m").get<double>(), 0.0);  // free-rolling
  const auto& line = m.at("profiles").at("centre_line");
  EXPECT_TRUE(std::isfinite(line.at("flatness_before_m").get<double>()));
  EXPECT_TRUE(std::isfinite(line.at("flatness_after_m").get<double>()));
  // the CSVs and the run file's series hold the same rows, every 10 ms
  const auto table = dem::io::read_series(out / "run.h5", "machine_pressure_roller");
  const std::size_t rows = static_cast<std::size_t>(std::floor(m.at("duration_s").get<double>() / 0.01 + 1e-9)) + 1;
  EXPECT_EQ(table.row_count(), rows);
  std::ifstream csv(out / "machine" / "body_pressure_roller.csv");
  std::string header;
  std::getline(csv, header);
  std::size_t csv_rows = 0;
  for (std::string l; std::getline(csv, l);) ++csv_rows;
  EXPECT_EQ(csv_rows, rows);
  const auto spin = std::find(table.columns.begin(), table.columns.end(), "spin_rad_s") - table.columns.begin();
  ASSERT_LT(static_cast<std::size_t>(spin), table.columns.size());
  EXPECT_NEAR(table.at(table.row_count() - 1, static_cast<std::size_t>(spin)), 290.0 * 2 * std::numbers::pi / 60.0, 0.01);
  EXPECT_TRUE(std::filesystem::exists(out / "machine" / "profiles.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "machine" / "machine_summary.csv"));
  // the penetrometer's firmness at 5, 10 and 20 mm (not 30 or 50: it went 20 mm), and its record
  const auto& lab = summary.at("lab");
  std::printf("firmness at 5 / 10 / 20 mm: %.1f / %.1f / %.1f kPa\n", lab.at("firmness_kPa_at_depth_mm").at("5").get<double>(),
              lab.at("firmness_kPa_at_depth_mm").at("10").get<double>(), lab.at("firmness_kPa_at_depth_mm").at("20").get<double>());
  for (const char* depth : {"5", "10", "20"}) EXPECT_GT(lab.at("firmness_kPa_at_depth_mm").at(depth).get<double>(), 0.0);
  EXPECT_FALSE(lab.at("firmness_kPa_at_depth_mm").contains("30"));
  EXPECT_TRUE(std::filesystem::exists(out / "lab" / "penetration.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "lab" / "firmness_curve.svg"));
  EXPECT_TRUE(std::filesystem::exists(out / "machine" / "profile_centre_line.svg"));
  // snapshots go on through the pass: t = 0, 0.1, 0.2, 0.25 (bed), 0.3, 0.4, 0.5 (pass)
  EXPECT_EQ(dem::io::snapshot_count(out / "run.h5"), 7u);
}

class MachineSceneErrors : public ::testing::Test {
 protected:
  void expect_refused(const std::map<int, std::string>& replaced, const std::string& where, const std::string& key,
                      const std::string& reason) {
    write_text(dir_ / "scene.yaml", reduced_seedbed_scene(replaced));
    const CliResult r = run_rollsim({"run", "scene.yaml", "-o", "out"}, dir_.path());
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(where), std::string::npos) << "expected '" << where << "' in:\n" << r.output;
    EXPECT_NE(r.output.find("key '" + key + "'"), std::string::npos) << "expected key " << key << " in:\n" << r.output;
    EXPECT_NE(r.output.find(reason), std::string::npos) << "expected '" << reason << "' in:\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << "the output folder was created for a refused scene";
  }
  ScratchDir dir_;
};

TEST_F(MachineSceneErrors, UnknownKeyOfTheMachineSection) {
  expect_refused({{31, "  substep: 10"}}, "scene.yaml:31:", "machine.substep", "did you mean 'substeps'?");
}

TEST_F(MachineSceneErrors, PivotHeightIsANumberOrAuto) {
  expect_refused({{29, "  pivot_m: [0.86, 0.06, high]"}}, "scene.yaml:29:", "machine.pivot_m", "z (or auto) must be a number");
}

TEST_F(MachineSceneErrors, MissingMachineFile) {
  expect_refused({{20, "  file: no_such_machine.yaml"}}, "scene.yaml:20:", "machine.file", "file not found");
}

TEST_F(MachineSceneErrors, SteadyWindowAfterThePass) {
  expect_refused({{32, "  steady_from_s: 0.3"}}, "scene.yaml:32:", "machine.steady_from_s", "before the end of the pass");
}

TEST_F(MachineSceneErrors, AnOverrideOfAnUnknownMachineKeyNamesTheOverride) {
  expect_refused({{26, "    frame/mas_kg: 3.0"}}, "seedbed_finisher.yaml", "frame.mas_kg", "frame/mas_kg");
}

TEST_F(MachineSceneErrors, APenetrometerOfAMaterialTheSceneLacks) {
  expect_refused({{36, "measure: {penetrometer: {at_m: [0.1, 0.06], material: brass}}"}}, "scene.yaml:36:", "measure.penetrometer",
                 "'brass' is not a scene material");
}

TEST_F(MachineSceneErrors, APenetrometerPointIsXAndY) {
  expect_refused({{36, "measure: {penetrometer: {at_m: [0.1, 0.06, 0.0], material: steel}}"}}, "scene.yaml:36:",
                 "measure.penetrometer.at_m", "must be [x, y]");
}

TEST_F(MachineSceneErrors, APenetrometerPlacementIsAPointOrANamedOne) {
  expect_refused({{36, "measure: {penetrometer: {at_m: middle, material: steel}}"}}, "scene.yaml:36:",
                 "measure.penetrometer.at_m", "must be [x, y], highest or centre_of_mass, got 'middle'");
}

TEST_F(MachineSceneErrors, EveryPenetrometerPointIsXAndY) {
  expect_refused({{36, "measure: {penetrometer: {points_m: [[0.1, 0.06], [0.2, 0.06, 0.0]], material: steel}}"}},
                 "scene.yaml:36:", "measure.penetrometer.points_m", "each point must be [x, y]");
}

TEST_F(MachineSceneErrors, OnePenetrometerPointOrSeveralNotBoth) {
  expect_refused({{36, "measure: {penetrometer: {at_m: [0.1, 0.06], points_m: [[0.2, 0.06]], material: steel}}"}},
                 "scene.yaml:36:", "measure.penetrometer.points_m", "either at_m");
}

TEST_F(MachineSceneErrors, APlacementThatIsNotOneOfTheTwo) {
  expect_refused({{29, "  pivot_m: [0.86, 0.06, auto]\n  place_on: highest"}}, "scene.yaml:30:", "machine.place_on",
                 "clear_of_soil");
}

TEST_F(MachineSceneErrors, LoweredOntoTheSoilOrHeldAtADepthNotBoth) {
  expect_refused({{29, "  pivot_m: [0.86, 0.06, auto]\n  prescribed_depth: {roller: pressure_roller, depth_m: 0.04}\n"
                       "  lower_onto_soil: {speed_m_s: 0.1}"}},
                 "scene.yaml:31:", "machine.lower_onto_soil", "not both");
}

TEST_F(MachineSceneErrors, ALoweringSpeedMustBePositive) {
  expect_refused({{29, "  pivot_m: [0.86, 0.06, auto]\n  lower_onto_soil: {speed_m_s: 0}"}}, "scene.yaml:30:",
                 "machine.lower_onto_soil.speed_m_s", "> 0");
}

TEST_F(MachineSceneErrors, APrescribedDepthOfARollerTheMachineLacks) {
  expect_refused({{29, "  pivot_m: [0.86, 0.06, auto]\n  prescribed_depth: {roller: press_roller, depth_m: 0.04}"}},
                 "scene.yaml:30:", "machine.prescribed_depth.roller",
                 "the machine has no roller 'press_roller' (it has forming_cone_roller, pressure_roller)");
}

TEST_F(MachineSceneErrors, ARollerMaterialTheSceneLacks) {
  // the rollers are steel: a scene without steel cannot run them
  expect_refused({{7, "  iron: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}"},
                  {10, "  - {pair: [soil, iron], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}"},
                  {12, "  - {name: floor, material: iron, shape: {type: plane, normal: [0, 0, 1]}}"},
                  {13, "  - {name: start_wall, material: iron, shape: {type: plane, normal: [1, 0, 0]}}"},
                  {14, "  - {name: end_wall, material: iron, shape: {type: plane, normal: [-1, 0, 0]}, position: [0.7, 0, 0]}"},
                  {15, "  - {name: side_right, material: iron, shape: {type: plane, normal: [0, 1, 0]}}"},
                  {16, "  - {name: side_left, material: iron, shape: {type: plane, normal: [0, -1, 0]}, position: [0, 0.12, 0]}"}},
                 "scene.yaml:20:", "machine.file", "steel");
}

}  // namespace
}  // namespace rollsim::test
