// `rollsim compare` reads this tool's values from run folders' summary.json and prints (and writes as CSV)
// every row of the paper's tables next to them, with the paper's error definition.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/csv_table.h"
#include "tests/app/rollsim_cli.h"
#include "tests/support/scratch_dir.h"

namespace rollsim::test {
namespace {

TEST(CompareCommand, RunValuesLandInThePapersRows) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "stack");
  std::filesystem::create_directories(dir / "pen90");
  std::filesystem::create_directories(dir / "bed");
  write_text(dir / "stack" / "summary.json", R"({"lab": {"stacking_angle_deg": 40.5}})");
  write_text(dir / "pen90" / "summary.json",
             R"({"lab": {"block_diameter_mm": 90, "firmness_kPa_at_depth_mm": {"5": 88.0, "30": 190.0}}})");
  write_text(dir / "bed" / "summary.json",
             R"({"machine": {"profiles": {"centre": {"flatness_before_m": 0.25, "flatness_after_m": 0.016}}},
                 "lab": {"firmness_50mm_kPa": 200.0}})");
  const std::string paper = std::string(ROLLSIM_SOURCE_DIR) + "/data/paper";
  const CliResult r = run_rollsim({"compare", "--paper-data", paper, "--stacking", "stack", "--penetration", "pen90",
                                   "--seedbed", "bed", "--csv", "compare.csv"},
                                  dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto t = support::read_csv(dir / "compare.csv");
  ASSERT_EQ(t.row_count(), 22u);  // stacking + 15 + 3 + 3
  int filled = 0;
  for (std::size_t row = 0; row < t.row_count(); ++row) {
    const std::string simulated = t.rows[row][t.column("simulated")].text;
    if (simulated.empty()) continue;
    ++filled;
    const double m = t.number(row, t.column("measured")), s = t.number(row, t.column("simulated"));
    EXPECT_NEAR(t.number(row, t.column("error_pct")), 100 * std::abs(m - s) / m, 1e-6);
  }
  EXPECT_EQ(filled, 7);  // stacking, 2 of Table 2, 1 of Table 12, all 3 of Table 13
  EXPECT_NE(r.output.find("flatness_after_finishing_mm"), std::string::npos);
}

// --depth cone_base compares the penetration and seedbed runs by the hand instrument's reading (the cone base's depth
// below the surface) instead of the tip's below first contact; another name is refused.
TEST(CompareCommand, TheConeBaseReadingIsComparedWhenAskedFor) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "pen90");
  write_text(dir / "pen90" / "summary.json",
             R"({"lab": {"block_diameter_mm": 90, "firmness_kPa_at_depth_mm": {"30": 300.0},
                         "firmness_kPa_at_cone_base_depth_mm": {"30": 190.0}}})");
  const std::string paper = std::string(ROLLSIM_SOURCE_DIR) + "/data/paper";
  // the simulated value of the row measured at `measured` when the runs `runs` ("--penetration", "pen90", ...) are
  // compared with the options `extra`
  const auto simulated_for = [&](double measured, std::vector<std::string> args, const std::vector<std::string>& extra) {
    args.insert(args.begin(), {"compare", "--paper-data", paper, "--csv", "compare.csv"});
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = run_rollsim(args, dir.path());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto t = support::read_csv(dir / "compare.csv");
    for (std::size_t row = 0; row < t.row_count(); ++row)
      if (!t.rows[row][t.column("simulated")].text.empty() && t.number(row, t.column("measured")) == measured)
        return t.number(row, t.column("simulated"));
    return -1.0;
  };
  EXPECT_EQ(simulated_for(195.4, {"--penetration", "pen90"}, {}), 300.0);
  EXPECT_EQ(simulated_for(195.4, {"--penetration", "pen90"}, {"--depth", "cone_base"}), 190.0);
  // and a seedbed run's firmness at 50 mm (Table 13's 190.1)
  std::filesystem::create_directories(dir / "bed");
  write_text(dir / "bed" / "summary.json",
             R"({"machine": {"profiles": {"centre": {"flatness_before_m": 0.25, "flatness_after_m": 0.016}}},
                 "lab": {"firmness_50mm_kPa": 700.0, "firmness_kPa_at_cone_base_depth_mm": {"50": 900.0}}})");
  EXPECT_EQ(simulated_for(190.1, {"--seedbed", "bed"}, {}), 700.0);
  EXPECT_EQ(simulated_for(190.1, {"--seedbed", "bed"}, {"--depth", "cone_base"}), 900.0);
  const CliResult bad = run_rollsim({"compare", "--paper-data", paper, "--penetration", "pen90", "--depth", "tip"}, dir.path());
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--depth"), std::string::npos) << bad.output;
}

TEST(CompareCommand, AMissingKeyNamesTheFileAndTheKey) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "stack");
  write_text(dir / "stack" / "summary.json", R"({"lab": {}})");
  const std::string paper = std::string(ROLLSIM_SOURCE_DIR) + "/data/paper";
  const CliResult r = run_rollsim({"compare", "--paper-data", paper, "--stacking", "stack"}, dir.path());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("stack/summary.json: key 'lab/stacking_angle_deg' missing"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rollsim::test
