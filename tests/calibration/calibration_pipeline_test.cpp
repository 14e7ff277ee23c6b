// `rollsim calibrate` end to end at reduced scale, with the fake runner standing in for the simulator:
// a firmness-like response of four bond parameters (one without effect) is calibrated through
// Plackett-Burman screening, steepest ascent and a Box-Behnken design, as the paper's section 3.4.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "support/atomic_file.h"
#include "calibration/calibration_pipeline.h"
#include "support/input_error.h"
#include "sweep_fixture.h"

namespace rollsim::calibration {
namespace {

using Calibrate = sweep_testing::ScratchDir;

// a, b, c: the active parameters in path-step units; sigma has no effect.
const char* firmness =
    "100 + 45 * ((bond_kn - 1e6) / 1.5e6) + 40 * ((bond_kt - 1e6) / 1.5e6) + 30 * (bond_radius - 11)"
    " + 3 * ((bond_kn - 1e6) / 1.5e6) ^ 2 + 5 * ((bond_kt - 1e6) / 1.5e6) * (bond_radius - 11)";

std::string cal_file(const std::string& scene) {
  return fmt::format(R"(name: reduced firmness calibration
description: the paper's section 3.4 sequence on a known response
scene: {}
response: {{key: needle.firmness_kPa, name: firmness_kPa}}
target: {{value: 201.6, sd: 2.0}}
set: {{duration_s: 0.1}}
jobs: 2
factors:
  - {{name: kn, key: bond.kn, low: 1.0e6, high: 7.0e6}}
  - {{name: kt, key: bond.kt, low: 1.0e6, high: 7.0e6}}
  - {{name: sigma, key: bond.sigma, low: 0.1, high: 1.0}}
  - {{name: radius, key: bond.radius, low: 11, high: 15}}
screening: {{design: plackett_burman, runs: 12, significance: 0.05}}
steepest_ascent: {{points: 5, step: 0.5, origin: low}}
response_surface: {{design: box_behnken, centre_points: 5, model: quadratic}}
verify: {{replicates: 3}}
bootstrap: {{replicates: 100, seed: 3}}
)",
                     scene);
}

TEST_F(Calibrate, ScreeningPathAndBoxBehnkenReachTheTargetAndTheReportHasEveryTable) {
  scene({{"needle.firmness_kPa", firmness}}, 0.0, 2.0);
  write("firmness.cal.yaml", cal_file("scene.yaml"));
  const CalibrationSpec spec = read_calibration_spec(path("firmness.cal.yaml"));
  CalibrationRunOptions options;
  options.out_dir = path("out");
  options.runner = sweep_testing::fake_runner();
  const CalibrationResult result = run_calibration(spec, options);

  ASSERT_EQ(result.stages.size(), 4u);
  EXPECT_EQ(result.stages[0].kind, "screening");
  EXPECT_EQ(result.stages[1].kind, "steepest_ascent");
  EXPECT_EQ(result.stages[2].kind, "response_surface");
  EXPECT_EQ(result.stages[3].kind, "verification");
  // Screening keeps the three parameters with an effect and fixes sigma at its centre.
  EXPECT_EQ(result.active, (std::vector<bool>{true, true, false, true}));
  std::ifstream row(path("out") / "3-response-surface" / "sweep" / "runs" / "row-0001" / "row.json");
  std::stringstream row_text;
  row_text << row.rdbuf();
  EXPECT_NE(row_text.str().find("bond.sigma=0.55"), std::string::npos) << row_text.str();
  // The path recentred the design on its run nearest 201.6 with one path step as the half range: 0.5
  // coded (1.5e6 N/m) for kn, which has the largest effect, and in proportion to the effects for the others.
  EXPECT_EQ(result.stages[2].design.runs(), 17);
  const auto& b = result.stages[0].fit->fit.coefficients;  // intercept, kn, kt, sigma, radius
  EXPECT_DOUBLE_EQ(result.codings[0].half_range, 1.5e6);
  EXPECT_NEAR(result.codings[1].half_range / 3.0e6, 0.5 * b(2) / b(1), 1e-12);
  EXPECT_NEAR(result.codings[3].half_range / 2.0, 0.5 * b(4) / b(1), 1e-12);
  const auto path_runs = result.stages[1].results.numbers(result.stages[1].results.column("kn"));
  EXPECT_NE(std::find(path_runs.begin(), path_runs.end(), result.codings[0].centre), path_runs.end());
  // The fit is good, the optimum hits the target on the surface, the verification runs near it.
  const FitReport& fit = *result.stages[2].fit;
  EXPECT_GT(fit.statistics.r2, 0.99);
  ASSERT_TRUE(result.optimization->level_set.reachable);
  EXPECT_NEAR(fit.fit.surface().value(result.optimization->level_set.nearest), 201.6, 1e-6);
  ASSERT_TRUE(result.optimization->bootstrap.has_value());
  ASSERT_TRUE(result.verification.has_value());
  EXPECT_EQ(result.verification->responses.size(), 3u);
  EXPECT_NEAR(result.verification->mean, 201.6, 6.0);
  EXPECT_EQ(result.verification->settings[2], 0.55);

  const std::string report = support::read_text_file(result.report);
  for (const char* section : {"## 1. Screening: Plackett-Burman design, 12 runs", "## 2. Steepest ascent",
                              "## 3. Response surface: Box-Behnken design, 17 runs", "## 4. Verification", "ANOVA",
                              "Adeq Precision", "Settings that hit the target", "nearest to centre", "bootstrap median",
                              "error vs target %", "relative error"}) {
    EXPECT_NE(report.find(section), std::string::npos) << section;
  }
  for (const auto& plot : result.stages[2].plots) {
    EXPECT_TRUE(std::filesystem::exists(path("out") / "3-response-surface" / "plots" / plot)) << plot;
    EXPECT_NE(report.find("3-response-surface/plots/" + plot), std::string::npos) << plot;
  }

  // Calibrating again resumes every stage: not one run is repeated.
  const auto runs_before = events().size();
  run_calibration(spec, options);
  EXPECT_EQ(events().size(), runs_before);
}

// The paper's Table 12: the calibrated values verified on each clod size against its own measurement. A
// condition's key shifts the response by 10 per unit; each condition's runs land in their own folder.
TEST_F(Calibrate, VerificationAtEachConditionAgainstItsOwnTarget) {
  scene({{"needle.firmness_kPa", std::string(firmness) + " + 10 * clod_size"}}, 0.0, 2.0);
  std::string text = cal_file("scene.yaml");
  text.replace(text.find("verify: {replicates: 3}"), 23,
               "verify:\n  replicates: 3\n  conditions:\n"
               "    - {name: small, set: {clod.size: -1}, target: 190}\n"
               "    - {name: large, set: {clod.size: 1}, target: 215}\n");
  write("sizes.cal.yaml", text);
  const CalibrationSpec spec = read_calibration_spec(path("sizes.cal.yaml"));
  ASSERT_EQ(spec.verify_conditions.size(), 2u);
  CalibrationRunOptions options;
  options.out_dir = path("out");
  options.runner = sweep_testing::fake_runner();
  const CalibrationResult result = run_calibration(spec, options);
  ASSERT_EQ(result.stages.size(), 5u);  // screening, path, surface, and one verification stage per condition
  ASSERT_TRUE(result.verification.has_value());
  const VerificationResult& v = *result.verification;
  ASSERT_EQ(v.conditions.size(), 2u);
  EXPECT_EQ(v.conditions[0].name, "small");
  EXPECT_EQ(v.conditions[0].responses.size(), 3u);
  EXPECT_NEAR(v.conditions[0].mean, 191.6, 6.0);  // the calibration's 201.6, less 10
  EXPECT_NEAR(v.conditions[1].mean, 211.6, 6.0);
  EXPECT_NEAR(v.conditions[1].relative_error_pct, 100.0 * (v.conditions[1].mean - 215.0) / 215.0, 1e-9);
  EXPECT_EQ(v.responses.size(), 6u);  // the pooled runs, against the calibration's target
  EXPECT_NEAR(v.mean, 0.5 * (v.conditions[0].mean + v.conditions[1].mean), 1e-9);
  for (const char* name : {"small", "large"})
    EXPECT_TRUE(std::filesystem::exists(path("out") / "4-verification" / name / "sweep" / "results.csv")) << name;
  const std::string report = support::read_text_file(result.report);
  EXPECT_NE(report.find("| small | 3 |"), std::string::npos) << report;
  EXPECT_NE(report.find("Verification at large"), std::string::npos);

  // a condition may not set a calibrated factor
  text.replace(text.find("clod.size: 1}"), 13, "bond.kn: 2e6}");
  write("bad.cal.yaml", text);
  try {
    read_calibration_spec(path("bad.cal.yaml"));
    FAIL() << "no error";
  } catch (const support::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("factor 'kn'"), std::string::npos) << e.what();
  }
}

// Beyond the paper: every point of a measured curve fitted at once. The second point is the first plus 50, so
// targets 201.6 and 251.6 can both be met: the curve's minimum misses by little more than the noise, and its
// verification lands on the target as the single-target chain does; the stages follow in their folders.
TEST_F(Calibrate, TheWholeCurveIsFittedByWeightedLeastSquaresAndVerified) {
  scene({{"needle.firmness_kPa", firmness}, {"needle.deeper_kPa", std::string(firmness) + " + 50"}}, 0.0, 2.0);
  std::string text = cal_file("scene.yaml");
  text += "curve:\n  points:\n    - {key: needle.firmness_kPa, target: 201.6, sd: 2}\n"
          "    - {key: needle.deeper_kPa, target: 251.6, sd: 2}\n";
  write("curve.cal.yaml", text);
  const CalibrationSpec spec = read_calibration_spec(path("curve.cal.yaml"));
  ASSERT_EQ(spec.curve_points.size(), 2u);
  EXPECT_EQ(spec.curve_points[1].name, "curve_needle_deeper_kPa");
  CalibrationRunOptions options;
  options.out_dir = path("out");
  options.runner = sweep_testing::fake_runner();
  const CalibrationResult result = run_calibration(spec, options);
  ASSERT_TRUE(result.curve.has_value());
  ASSERT_EQ(result.curve->points.size(), 2u);
  EXPECT_GT(result.curve->points[1].r2, 0.99);
  EXPECT_LT(result.curve->rms_miss, 2.0);
  EXPECT_NEAR(result.curve->points[1].at_curve_fit - result.curve->points[0].at_curve_fit, 50.0, 2.0);
  ASSERT_TRUE(result.curve_verification.has_value());
  EXPECT_EQ(result.curve_verification->responses.size(), 3u);
  EXPECT_NEAR(result.curve_verification->mean, 201.6, 6.0);
  EXPECT_EQ(result.stages[4].kind, "curve_fit");
  EXPECT_TRUE(std::filesystem::exists(path("out") / "5-curve-fit" / "curve_fit.json"));
  EXPECT_TRUE(std::filesystem::exists(path("out") / "5-curve-fit" / "fit_curve_needle_deeper_kPa.txt"));
  EXPECT_TRUE(std::filesystem::exists(path("out") / "6-curve-fit-verification" / "sweep" / "results.csv"));
  const std::string report = support::read_text_file(result.report);
  EXPECT_NE(report.find("Result of the whole-curve fit"), std::string::npos);
  EXPECT_NE(report.find("`needle.deeper_kPa`"), std::string::npos);
}

// A replicated response-surface design (the pile's angle scatters between packings): each of the CCD's runs at
// three seeds, every run its own seed, the fit's pure error from all the replicates (df = runs - distinct
// points) and the lack of fit tested against it; the noise's sd comes back as the pure error's root mean square.
TEST_F(Calibrate, ReplicatedDesignRunsEveryPointAtItsOwnSeedsAndTakesPureErrorFromThem) {
  scene({{"pile.angle_deg", "15 + 40 * mu_s + 20 * mu_r - 10 * (mu_s - 0.6) ^ 2"}}, 0.0, 1.5);
  write("pile.cal.yaml", R"(name: replicated stacking calibration
scene: scene.yaml
response: {key: pile.angle_deg, name: angle_deg}
target: {value: 39.0}
jobs: 2
factors:
  - {name: mu_s, key: mu_s, low: 0.3, high: 0.9}
  - {name: mu_r, key: mu_r, low: 0.05, high: 0.15}
response_surface: {design: central_composite, alpha: rotatable, centre_points: 3, replicates: 3}
verify: {replicates: 2}
bootstrap: {replicates: 50}
)");
  const CalibrationSpec spec = read_calibration_spec(path("pile.cal.yaml"));
  EXPECT_EQ(spec.response_surface.replicates, 3);
  CalibrationRunOptions options;
  options.out_dir = path("out");
  options.runner = sweep_testing::fake_runner();
  const CalibrationResult result = run_calibration(spec, options);
  const StageResult& surface = result.stages[0];
  ASSERT_EQ(surface.kind, "response_surface");
  EXPECT_EQ(surface.design.runs(), 33);  // (4 factorial + 4 axial + 3 centre) x 3
  EXPECT_NE(surface.title.find("11 runs x 3 replicates = 33 runs"), std::string::npos) << surface.title;
  const auto seeds = surface.results.numbers(surface.results.column("seed"));
  EXPECT_EQ(std::set<double>(seeds.begin(), seeds.end()).size(), 33u);
  EXPECT_EQ(surface.results.number(32, surface.results.column("block")), 3.0);
  const AnovaTable& anova = surface.fit->anova;
  ASSERT_TRUE(anova.pure_error.has_value());
  ASSERT_TRUE(anova.lack_of_fit.has_value());
  EXPECT_EQ(anova.pure_error->df, 33 - 9);  // 9 distinct points: 4 factorial, 4 axial, the centre
  EXPECT_EQ(anova.lack_of_fit->df, 9 - 6);  // distinct points less the quadratic's 6 terms
  EXPECT_NEAR(std::sqrt(*anova.pure_error->ms), 1.5, 0.6);
  EXPECT_GT(*anova.lack_of_fit->p, 0.001);  // the response is quadratic: no lack of fit beyond chance
  ASSERT_TRUE(result.verification.has_value());
  EXPECT_NEAR(result.verification->mean, 39.0, 3.0);
  // Resumed, not one run is repeated.
  const auto runs_before = events().size();
  run_calibration(spec, options);
  EXPECT_EQ(events().size(), runs_before);

  std::string text = support::read_text_file(path("pile.cal.yaml"));
  text.replace(text.find("replicates: 3"), 13, "replicates: 0");
  write("zero.cal.yaml", text);
  try {
    read_calibration_spec(path("zero.cal.yaml"));
    FAIL() << "no error";
  } catch (const support::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("zero.cal.yaml:9:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("replicates must be at least 1"), std::string::npos) << e.what();
  }
}

TEST_F(Calibrate, UnknownKeyInTheCalFileIsAnErrorWithFileLineAndColumn) {
  write("bad.cal.yaml", cal_file("scene.yaml") + "verify: {replicates: 3}\n");
  EXPECT_THROW(read_calibration_spec(path("bad.cal.yaml")), support::InputError);  // "verify" twice
  std::string text = cal_file("scene.yaml");
  text.replace(text.find("runs: 12"), 8, "rusn: 12");
  write("typo.cal.yaml", text);
  try {
    read_calibration_spec(path("typo.cal.yaml"));
    FAIL() << "no error";
  } catch (const support::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("typo.cal.yaml:13:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("key 'screening.rusn': unknown key"), std::string::npos) << e.what();  // the scene's reader's words
  }
}

}  // namespace
}  // namespace rollsim::calibration
