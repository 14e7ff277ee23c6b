// The comparison rows hold every row of the paper's Tables 2, 12 and 13 and the stacking angle; the
// paper's printed errors follow |measured - simulated| / measured, not the usual / simulated.
#include "lab/paper_comparison.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <cmath>

namespace rollsim::lab {
namespace {

const std::filesystem::path kPaper = std::filesystem::path(ROLLSIM_SOURCE_DIR) / "data/paper";

TEST(PaperComparison, EveryRowOfTheTablesIsThere) {
  const auto rows = paper_rows(kPaper);
  std::size_t t2 = 0, t12 = 0, t13 = 0, stacking = 0;
  for (const auto& r : rows) t2 += r.table == "table2", t12 += r.table == "table12", t13 += r.table == "table13",
                             stacking += r.table == "stacking";
  EXPECT_EQ(t2, 15u);  // 5 depths x 3 clod sizes
  EXPECT_EQ(t12, 3u);
  EXPECT_EQ(t13, 3u);
  EXPECT_EQ(stacking, 1u);
}

TEST(PaperComparison, ThePapersPrintedErrorsAreRelativeToTheMeasuredValue) {
  int checked = 0;
  for (const auto& r : paper_rows(kPaper)) {
    if (!r.paper_simulated || !r.paper_error_pct) continue;
    const double of_measured = 100 * relative_error_of_measured(r.measured, *r.paper_simulated);
    const double of_simulated = 100 * relative_error_of_simulated(r.measured, *r.paper_simulated);
    EXPECT_NEAR(of_measured, *r.paper_error_pct, 0.05 + 1e-9) << r.table << " " << r.quantity << " " << r.condition;
    std::printf("%-8s %-30s %-12s printed %.1f %%, |m-s|/m %.2f %%, |m-s|/s %.2f %%\n", r.table.c_str(), r.quantity.c_str(),
                r.condition.c_str(), *r.paper_error_pct, of_measured, of_simulated);
    ++checked;
  }
  EXPECT_EQ(checked, 7);  // stacking, 3 of Table 12, 3 of Table 13
}

TEST(PaperComparison, SimulatedValuesLandInTheirRows) {
  auto rows = paper_rows(kPaper);
  SimulatedValues v;
  v.stacking_angles_deg = {40.0};
  v.firmness_kPa = {{90, {{30, 190.0}, {5, 95.0}}}};
  v.flatness_after_mm = {15.0};
  fill_simulated(rows, v);
  int filled = 0;
  for (const auto& r : rows) {
    if (!r.simulated) continue;
    ++filled;
    if (r.table == "table12") {
      EXPECT_EQ(r.condition, "block 90 mm");
      EXPECT_NEAR(*r.error_pct(), 100 * 5.4 / 195.4, 1e-9);
    }
  }
  EXPECT_EQ(filled, 5);  // stacking, two of Table 2, one of Table 12, one of Table 13
  const std::string table = comparison_table(rows);
  EXPECT_NE(table.find("block 90 mm, depth 30 mm"), std::string::npos);
}

TEST(PaperComparison, RepeatedStackingSeedsGiveTheirMeanAndSpread) {
  auto rows = paper_rows(kPaper);
  SimulatedValues v;
  v.stacking_angles_deg = {38.0, 41.0, 41.0};  // mean 40, sample sd sqrt(3) = 1.73
  fill_simulated(rows, v);
  ASSERT_EQ(rows.front().table, "stacking");
  EXPECT_NEAR(*rows.front().simulated, 40.0, 1e-12);
  EXPECT_NEAR(*rows.front().error_pct(), 100 * 1.0 / 39.0, 1e-9);
  EXPECT_EQ(rows.front().condition, "mean of 3 runs, sd 1.73 deg, range 38.0-41.0");
}

TEST(PaperComparison, RepeatedPenetrationsGiveTheirMeanSdAndTheCurvesChecks) {
  auto rows = paper_rows(kPaper);
  SimulatedValues v;
  // two repeats of the 90 mm clod at 10 and 30 mm, one at 50 mm
  v.firmness_kPa = {{90, {{10, 110.0}, {30, 190.0}, {50, 280.0}}}, {90, {{10, 130.0}, {30, 210.0}}}};
  fill_simulated(rows, v);
  const auto row = std::find_if(rows.begin(), rows.end(), [](const ComparisonRow& r) {
    return r.table == "table2" && r.condition == "block 90 mm, depth 30 mm";
  });
  ASSERT_NE(row, rows.end());
  EXPECT_NEAR(*row->simulated, 200.0, 1e-12);
  EXPECT_EQ(row->simulated_runs, 2u);
  EXPECT_NEAR(*row->simulated_sd, std::sqrt(200.0), 1e-9);  // deviations of 10 and 10 over n - 1 = 1
  const auto checks = firmness_curve_checks(rows);
  ASSERT_EQ(checks.size(), 1u);
  EXPECT_EQ(checks[0].block_mm, 90);
  EXPECT_EQ(checks[0].points, 3u);
  EXPECT_EQ(checks[0].runs, 2u);
  // measured 120.3, 195.4, 274.1 against 120, 200, 280
  const double rmse = std::sqrt((0.3 * 0.3 + 4.6 * 4.6 + 5.9 * 5.9) / 3.0);
  EXPECT_NEAR(checks[0].rmse_kPa, rmse, 1e-9);
  EXPECT_NEAR(*checks[0].ratio_30_to_10, 200.0 / 120.0, 1e-12);
  EXPECT_NEAR(*checks[0].firmness_50mm_kPa, 280.0, 1e-12);
  EXPECT_NEAR(checks[0].worst_standard_error_pct, 100.0 * std::sqrt(200.0) / std::sqrt(2.0) / 120.0, 1e-9);  // at 10 mm
}

}  // namespace
}  // namespace rollsim::lab
