// Each calibration shipped in scenes/calibration/ runs end to end through the executable: `rollsim calibrate`
// on the CAL file as it is (its factors, keys, response, designs, optimisation and verification), with only its
// scene swapped for a reduced copy that reads the same keys and writes the same response. A factor key the
// scene does not have, a response the runs do not write, or a stage that cannot follow the one before (a
// Box-Behnken design after a screening that keeps fewer than 3 factors) fails here, not after hours of runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "tests/app/one_clod_scene.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;

const fs::path kCalibrations = fs::path(ROLLSIM_SOURCE_DIR) / "scenes" / "calibration";

// The shipped CAL file with its `scene:` line pointing at `scene`.
std::string with_scene(const std::string& cal_name, const std::string& scene) {
  std::string text = read_text(kCalibrations / cal_name);
  const auto at = text.find("\nscene: ");
  EXPECT_NE(at, std::string::npos) << cal_name;
  const auto end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, "scene: " + scene);
}

// stacking_angle_jkr.cal.yaml's keys: interactions.0 = [soil, soil] with JKR, interactions.1 = [soil, steel];
// writes lab.stacking_angle_deg. 250 spheres of 20 mm (the paper's surface energies on 10 mm spheres stand as a
// wall: a constant response has no surface) in a 0.2 x 0.1 m box (a fill 0.14 m tall), the baffle lifted at
// 0.1 m/s, 1.5 simulated seconds; a column one sphere high is part of the pile.
const char* const kStackingScene = R"(name: stacking_chain
time:
  step_s: auto
  stop_when: {kinetic_energy_below_J: 1.0e-6, check_every_s: 0.05, released_by_wall: baffle, max_time_s: 1.5}
domain: {lo: [-0.05, -0.05, -0.01], hi: [1.5, 0.15, 0.6], outside: remove}
contact_law: {normal: hertz, damping: hertz_restitution, tangential: mindlin_no_slip, rolling: cdt, cohesion: jkr}
materials:
  soil:  {density_kg_m3: 2680, shear_modulus_Pa: 1.2e6, poisson_ratio: 0.38}
  steel: {density_kg_m3: 7850, shear_modulus_Pa: 7.0e10, poisson_ratio: 0.3}
interactions:
  - {pair: [soil, soil], restitution: 0.45, friction_static: 0.32, friction_rolling: 0.10, surface_energy_J_m2: 5.5}
  - {pair: [soil, steel], restitution: 0.40, friction_static: 0.51, friction_rolling: 0.15}
walls:
  - {name: base_plate, material: steel, shape: {type: plane, normal: [0, 0, 1]}}
  - {name: back, material: steel, shape: {type: plate, size_m: [0.1, 0.4], normal: [1, 0, 0], axis_u: [0, 1, 0]}, position: [0, 0.05, 0.2]}
  - {name: side_right, material: steel, shape: {type: plane, normal: [0, 1, 0]}}
  - {name: side_left, material: steel, shape: {type: plane, normal: [0, -1, 0]}, position: [0, 0.1, 0]}
  - name: baffle
    material: steel
    shape: {type: plate, size_m: [0.1, 0.4], normal: [1, 0, 0], axis_u: [0, 1, 0]}
    position: [0.2, 0.05, 0.2]
    motion: {velocity_m_s: [0, 0, 0.1], start_s: 0.1}
particles:
  - fill: {region: {type: box, lo: [0, 0, 0], hi: [0.2, 0.1, 0.5]}, sizes: [{diameter_m: 0.020}], count: 250, material: soil, min_gap_m: 0.0001}
measure:
  stacking_angle: {column_width_m: 0.02, x_min_m: 0.0, flanks: right, fit_points: contour, min_column_height_m: 0.015}
output: {series_interval_s: 0.05}
)";

// firmness_bonded.cal.yaml's and firmness_ductile.cal.yaml's keys: interactions.0 = [soil, soil] with a bond (and its
// yield), the clod's face; writes lab.firmness_kPa_at_depth_mm.30.
// One bonded 50 mm clod of 10 mm spheres (tests/app/one_clod_scene.h), the needle 52 mm into it at 0.1 m/s (the
// curve's deepest point is 50 mm below first contact), or as deep as a reading at the cone base's depth needs.
std::string firmness_scene(double needle_depth_m) {
  OneClodScene scene;
  scene.time = "{step_s: auto, duration_s: 0.05}";
  scene.needle_speed_m_s = 0.1;
  scene.needle_depth_m = needle_depth_m;
  scene.template_cache_dir = "templates";
  scene.one_clod = true;  // the CAL file's verification conditions select the clod by its diameter
  return scene.text();
}

// Runs the chain; returns the number of verification runs it finished (rows of its results.csv).
std::size_t calibrate(const ScratchDir& dir, const std::string& cal_name, const std::string& scene_name,
                      const std::string& scene_text, const std::string& verification_stage) {
  write_text(dir / scene_name, scene_text);
  write_text(dir / cal_name, with_scene(cal_name, scene_name));
  const CliResult r = run_rollsim({"calibrate", cal_name, "-o", "out", "--jobs", "2"}, dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "report.md")) << r.output;
  std::printf("%s\n", r.output.substr(r.output.size() > 1500 ? r.output.size() - 1500 : 0).c_str());
  const fs::path results = dir / "out" / verification_stage / "sweep" / "results.csv";
  if (!fs::exists(results)) return 0;
  const std::string csv = read_text(results);
  return static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) - 1;  // less the header
}

TEST(ShippedCalFiles, TheStackingCalibrationRunsEndToEnd) {
  ScratchDir dir;
  EXPECT_EQ(calibrate(dir, "stacking_angle_jkr.cal.yaml", "stacking_chain.yaml", kStackingScene, "2-verification"),
            4u);  // verify.replicates
  EXPECT_TRUE(fs::exists(dir / "out" / "1-response-surface" / "fit.json"));
  // the CAL file's replicated design: its 30 runs at 4 seeds, each its own
  const std::string design = read_text(dir / "out" / "1-response-surface" / "design.csv");
  EXPECT_EQ(std::count(design.begin(), design.end(), '\n'), 1 + 120);
  EXPECT_NE(design.find(",centre,4,"), std::string::npos);
}

// A firmness CAL file's chain on the reduced clod: screening, steepest ascent, Box-Behnken, the verification on three
// clods and the whole-curve fit with its own verification.
void expect_firmness_chain_runs(const std::string& cal_name, double needle_depth_m = 0.052) {
  ScratchDir dir;
  write_text(dir / "one_clod.csv", "size_class_mm,volume_fraction_pct\n50,100\n");
  // The verification's three clod sizes by the CAL file's own key, smaller (40, 50 and 60 mm for 50, 90 and 130
  // mm) so that the suite stays short.
  std::string cal = with_scene(cal_name, "firmness_chain.yaml");
  // a CAL file on 5 mm spheres runs here on 10 mm ones, through its own key, so that the suite stays short
  if (const auto at = cal.find("sphere_diameter_m\": 0.005"); at != std::string::npos)
    cal.replace(at, std::string("sphere_diameter_m\": 0.005").size(), "sphere_diameter_m\": 0.010");
  for (const auto& [from, to] : {std::pair{"diameter_m\": 0.05}", "diameter_m\": 0.04}"},
                                 std::pair{"diameter_m\": 0.09}", "diameter_m\": 0.05}"},
                                 std::pair{"diameter_m\": 0.13}", "diameter_m\": 0.06}"}}) {
    const auto at = cal.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    cal.replace(at, std::string(from).size(), to);
  }
  write_text(dir / "firmness_chain.yaml", firmness_scene(needle_depth_m));
  write_text(dir / cal_name, cal);
  const CliResult r = run_rollsim({"calibrate", cal_name, "-o", "out", "--jobs", "2"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* stage : {"1-screening", "2-steepest-ascent", "3-response-surface"})
    EXPECT_TRUE(fs::exists(dir / "out" / stage / "sweep" / "results.csv")) << stage;
  for (const auto& [condition, block_mm] : {std::pair{"clod_50mm", 40}, std::pair{"clod_90mm", 50}, std::pair{"clod_130mm", 60}}) {
    const fs::path results = dir / "out" / "4-verification" / condition / "sweep" / "results.csv";
    ASSERT_TRUE(fs::exists(results)) << condition;
    const std::string csv = read_text(results);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << condition << ": four repeats and the header";
    // the run is labelled with the clod the condition's key selected
    const std::string summary = read_text(dir / "out" / "4-verification" / condition / "sweep" / "runs" / "row-0001" / "summary.json");
    EXPECT_NE(summary.find(fmt::format("\"block_diameter_mm\": {}", block_mm)), std::string::npos) << condition;
  }
  const std::string report = read_text(dir / "out" / "report.md");
  EXPECT_NE(report.find("| clod_130mm | 4 |"), std::string::npos) << r.output;
  // the whole-curve fit and its own verification on the three clods
  EXPECT_TRUE(fs::exists(dir / "out" / "5-curve-fit" / "curve_fit.json")) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "6-curve-fit-verification" / "clod_90mm" / "sweep" / "results.csv")) << r.output;
  EXPECT_NE(report.find("Result of the whole-curve fit"), std::string::npos);
}

TEST(ShippedCalFiles, TheFirmnessCalibrationRunsEndToEnd) { expect_firmness_chain_runs("firmness_bonded.cal.yaml"); }

TEST(ShippedCalFiles, TheDuctileFirmnessCalibrationRunsEndToEnd) { expect_firmness_chain_runs("firmness_ductile.cal.yaml"); }

// Its readings are at the cone base's depth, 22.4 mm above the tip: a 30 mm reading needs the tip 52.4 mm below the
// surface, so this needle goes 56 mm below first contact (which lies at or below the surface).
TEST(ShippedCalFiles, TheFineFirmnessCalibrationRunsEndToEnd) {
  expect_firmness_chain_runs("firmness_fine.cal.yaml", 0.056);
}

}  // namespace
}  // namespace rollsim::test
