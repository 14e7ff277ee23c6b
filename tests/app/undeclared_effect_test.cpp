// The discrepancy loop on data with an undeclared effect, with the real simulator (issue 7, item 6): the
// "measured" data are the simulator's own results with one candidate effect switched on, plus normal noise
// at a stated sd; the loop is handed only the baseline model and all four candidate effects
// (undeclared_effect/candidates.yaml), and must name the effect that made the data and cut the held-out
// error at least in half. On data from the baseline itself plus noise it must report no missing effect.
//
// The experiments are unconfined compression tests (lab/compression_test.h) of specimens settled once and
// read back from state files, so every run starts from the same particles and a run differs from another
// only by the settings asked for (the model is then a smooth function of the parameters, as the loop's
// quadratic surrogate needs):
//   bonded: a weak bonded clod of 40, 50 or 60 mm at water contents 0.216 / 0.256 / 0.296 and platen speeds
//           0.02 / 0.05 / 0.15 m/s (a one-factor-at-a-time star of 7 runs), the stress at 8, 12, 16 %
//           strain: moisture leaves a trend in water content, rate a trend in speed, confinement a trend in
//           clod size (the overburden at a bond's depth grows with the specimen's height);
//   loose:  a loose bed in a cup compressed to 4 to 12 % strain and unloaded, the permanent strain: no bond
//           forms between loose spheres, so only plastic compaction can act.
// A run's results depend only on its settings, so the tests share them through a memo: the baseline and
// design runs are made once for all cases (about 250 runs of 0.05 to 0.4 s in all).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>

#include "discrepancy/discrepancy_loop.h"
#include "discrepancy/loop_report.h"
#include "tests/app/rollsim_cli.h"

namespace rollsim::test {
namespace {

namespace fs = std::filesystem;
using discrepancy::LoopResult;
using discrepancy::SimulatedValues;

const fs::path kSource = fs::path(ROLLSIM_SOURCE_DIR) / "tests" / "app" / "undeclared_effect";

class UndeclaredEffect : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("rollsim_undeclared_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    fs::create_directories(*dir_ / "model");
    for (const char* f : {"clod_settle.yaml", "clod_compression.yaml", "loose_settle.yaml", "loose_compression.yaml", "one_clod.csv"})
      fs::copy_file(kSource / f, *dir_ / "model" / f);
    // the specimens, settled once
    for (int d : {40, 50, 60}) {
      const double m = d / 1000.0;
      const CliResult r = run_rollsim({"run", "clod_settle.yaml", "-o", fmt::format("clod{}", d), "--set",
                                       fmt::format("particles[0].soil_bed.classes[0].clod.diameter_m={}", m), "--set",
                                       fmt::format("particles[0].soil_bed.bin_m=[{}, {}, {}]", 1.6 * m, 1.6 * m, 1.2 * m)},
                                      *dir_ / "model");
      ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const CliResult r = run_rollsim({"run", "loose_settle.yaml", "-o", "loose"}, *dir_ / "model");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    memo_ = new std::map<std::string, SimulatedValues>;
  }
  static void TearDownTestSuite() {
    // kept after a failure, or when asked (ROLLSIM_KEEP_TEST_OUTPUT=1) to look at the reports
    if (!::testing::UnitTest::GetInstance()->Failed() && !std::getenv("ROLLSIM_KEEP_TEST_OUTPUT")) fs::remove_all(*dir_);
    else std::cout << "undeclared-effect runs kept in " << dir_->string() << "\n";
    delete dir_;
    delete memo_;
  }

  // The bonded study's conditions: the star around (50 mm, 0.256, 0.05 m/s), three strains each.
  static std::vector<std::vector<std::string>> bonded_conditions() {
    std::vector<std::vector<std::string>> rows;
    const std::vector<std::array<const char*, 3>> runs = {{"50", "0.256", "0.05"}, {"40", "0.256", "0.05"}, {"60", "0.256", "0.05"},
                                                          {"50", "0.216", "0.05"}, {"50", "0.296", "0.05"}, {"50", "0.256", "0.02"},
                                                          {"50", "0.256", "0.15"}};
    for (const auto& run : runs)
      for (const char* strain : {"8", "12", "16"}) rows.push_back({run[0], run[1], run[2], strain});
    return rows;
  }
  static std::vector<std::vector<std::string>> loose_conditions() {
    std::vector<std::vector<std::string>> rows;
    for (const char* strain : {"0.04", "0.05", "0.06", "0.07", "0.08", "0.09", "0.10", "0.11", "0.12"}) rows.push_back({strain});
    return rows;
  }

  // Writes study.yaml and loop.yaml for one of the two experiments into the case's folder.
  void write_study(const std::string& experiment) {
    case_dir_ = *dir_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(case_dir_);
    std::string study;
    if (experiment == "bonded") {
      study = "name: bonded_compression\ndata: data.csv\nmeasured: stress_kPa\nuncertainty: stress_sd_kPa\n"
              "scene: ../model/clod_compression.yaml\nrun_per: [clod_mm, water_content, speed_m_s]\nset:\n"
              "  - {key: \"particles[0].state_file.file\", column: clod_mm, values: {\"40\": clod40/bed.h5, \"50\": clod50/bed.h5, \"60\": clod60/bed.h5}}\n"
              "  - {key: \"interactions[0].moisture.water_content\", column: water_content}\n"
              "  - {key: measure.compression.speed_m_s, column: speed_m_s}\n"
              "simulated: \"lab.compression.stress_kPa_at_strain_pct.{strain_pct}\"\njobs: 2\n";
    } else {
      study = "name: loose_compression\ndata: data.csv\nmeasured: permanent_strain\nuncertainty: permanent_strain_sd\n"
              "scene: ../model/loose_compression.yaml\nrun_per: [max_strain]\nset:\n"
              "  - {key: measure.compression.max_strain, column: max_strain}\n"
              "simulated: lab.compression.permanent_strain\njobs: 2\n";
    }
    experiment_ = experiment;
    write_text(case_dir_ / "study.yaml", study);
    // Held out so that every condition is in both parts and the held-out part carries the effects. Bonded: every
    // third row, i.e. each condition's 16 % strain. The bond effects (moisture, rate, confinement) act through bond
    // failure, which comes past 12 % strain; a held-out part without post-failure rows of the conditions an effect
    // acts on measures the noise only, which no model halves. A seeded random third, as here before, did that for
    // the moisture case once the force sums' round-off changed. Loose: every other strain.
    const std::string hold_out = experiment == "bonded" ? "{every: 3}" : "{every: 2}";
    write_text(case_dir_ / "loop.yaml", "study: study.yaml\nhold_out: " + hold_out + "\n" + read_text(kSource / "candidates.yaml"));
  }

  // data.csv: the conditions and the measured column, with its stated sd.
  void write_data(const std::vector<double>& values, double sd) const {
    const bool bonded = experiment_ == "bonded";
    std::string csv = bonded ? "clod_mm,water_content,speed_m_s,strain_pct,stress_kPa,stress_sd_kPa\n"
                             : "max_strain,permanent_strain,permanent_strain_sd\n";
    const auto rows = bonded ? bonded_conditions() : loose_conditions();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      for (const auto& c : rows[r]) csv += c + ",";
      csv += fmt::format("{:.6g},{:.6g}\n", values.empty() ? 1.0 : values[r], sd);
    }
    write_text(case_dir_ / "data.csv", csv);
  }

  // The simulator through the sweep machinery, each distinct setting run once for all tests.
  discrepancy::StudyRunner memo_runner(const discrepancy::ResidualStudy& study, const discrepancy::MeasuredData& data) const {
    const discrepancy::StudyRunner real =
        discrepancy::sweep_study_runner(study, data, fs::path(ROLLSIM_BINARY_DIR) / "rollsim");
    const std::string experiment = experiment_;
    return [real, experiment](const std::vector<std::string>& sets, const fs::path& dir) {
      std::string key = experiment;
      for (const auto& s : sets) key += "\n" + s;
      if (const auto it = memo_->find(key); it != memo_->end()) return it->second;
      return memo_->emplace(key, real(sets, dir)).first->second;
    };
  }

  // "Measured": the model with the effect's settings (none: the baseline) plus noise of the stated sd.
  void make_measured_data(const std::vector<std::string>& effect, double sd, unsigned seed) {
    write_data({}, sd);  // the conditions, for the runner
    const auto spec = discrepancy::read_loop_spec(case_dir_ / "loop.yaml");
    const auto conditions = discrepancy::read_measured_data(spec.study.data, spec.study.measured, spec.study.uncertainty);
    const SimulatedValues truth = memo_runner(spec.study, conditions)(effect, case_dir_ / "truth");
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sd);
    std::vector<double> measured;
    for (double v : truth.mean) measured.push_back(v + noise(rng));
    write_data(measured, sd);
  }

  LoopResult run_loop() const {
    const auto spec = discrepancy::read_loop_spec(case_dir_ / "loop.yaml");
    const auto data = discrepancy::read_measured_data(spec.study.data, spec.study.measured, spec.study.uncertainty);
    const LoopResult r = discrepancy::run_discrepancy_loop(spec, data, memo_runner(spec.study, data), case_dir_ / "out");
    discrepancy::write_loop_report(spec, data, r, case_dir_ / "out");
    for (const auto& c : r.candidates)
      std::cout << fmt::format("  {:20s} best {:<10.4g} held-out rmse {:.4g} (baseline {:.4g}), training {:.4g}\n", c.name,
                               c.best.at(0), c.verified.rmse_held_out, r.baseline.rmse_held_out, c.verified.rmse_train);
    std::cout << "  verdict: " << r.verdict << "\n";
    return r;
  }

  // effect: the candidate's name; truth: the value its parameter had in the data, found within tolerance
  void expect_named(const LoopResult& r, const std::string& effect, double truth, double tolerance) const {
    EXPECT_TRUE(r.baseline_diagnosis.missing_effect_supported) << r.baseline_diagnosis.verdict;
    ASSERT_TRUE(r.chosen.has_value()) << r.verdict;
    const auto& c = r.candidates[*r.chosen];
    EXPECT_EQ(c.name, effect) << r.verdict;
    EXPECT_NEAR(c.best.at(0), truth, tolerance) << r.verdict;
    EXPECT_LE(c.verified.rmse_held_out, 0.5 * r.baseline.rmse_held_out) << r.verdict;
    EXPECT_TRUE(fs::exists(case_dir_ / "out" / "report.md"));
  }

  static fs::path* dir_;
  static std::map<std::string, SimulatedValues>* memo_;
  fs::path case_dir_;
  std::string experiment_;
};

fs::path* UndeclaredEffect::dir_ = nullptr;
std::map<std::string, SimulatedValues>* UndeclaredEffect::memo_ = nullptr;

constexpr double kStressSd_kPa = 0.1;  // about 3 % of the stresses
constexpr double kStrainSd = 0.001;    // a tenth of a per cent of strain

TEST_F(UndeclaredEffect, MoistureIsNamedAndHalvesTheHeldOutError) {
  write_study("bonded");
  make_measured_data({"interactions[0].moisture.bond_strength_slope_per_pct=-0.04"}, kStressSd_kPa, 11);
  const LoopResult r = run_loop();
  expect_named(r, "moisture", -0.04, 0.01);
}

TEST_F(UndeclaredEffect, LoadingRateIsNamedAndHalvesTheHeldOutError) {
  write_study("bonded");
  make_measured_data({"interactions[0].bond.rate.gain_per_decade=0.3"}, kStressSd_kPa, 12);
  const LoopResult r = run_loop();
  expect_named(r, "rate", 0.3, 0.075);
}

TEST_F(UndeclaredEffect, ConfinementIsNamedAndHalvesTheHeldOutError) {
  write_study("bonded");
  make_measured_data({"interactions[0].bond.confinement.strength_per_overburden_stress=3"}, kStressSd_kPa, 13);
  const LoopResult r = run_loop();
  expect_named(r, "confinement", 3.0, 0.75);
}

TEST_F(UndeclaredEffect, PlasticCompactionIsNamedAndHalvesTheHeldOutError) {
  write_study("loose");
  make_measured_data({"contact_law.normal=eepa", "interactions[0].eepa={plasticity_ratio: 0.35}"}, kStrainSd, 14);
  const LoopResult r = run_loop();
  expect_named(r, "plastic_compaction", 0.35, 0.05);
}

TEST_F(UndeclaredEffect, DataFromTheBaselineItselfHaveNoMissingEffect) {
  write_study("bonded");
  make_measured_data({}, kStressSd_kPa, 15);
  const LoopResult r = run_loop();
  EXPECT_FALSE(r.baseline_diagnosis.missing_effect_supported) << r.baseline_diagnosis.verdict;
  EXPECT_FALSE(r.chosen.has_value()) << r.verdict;
  EXPECT_NE(r.verdict.find("no missing effect"), std::string::npos) << r.verdict;
}

}  // namespace
}  // namespace rollsim::test
