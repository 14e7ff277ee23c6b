#include "lab/paper_comparison.h"

#include <boost/math/statistics/univariate_statistics.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support/csv_table.h"

namespace rollsim::lab {

double relative_error_of_measured(double measured, double simulated) {
  return std::abs(measured - simulated) / std::abs(measured);
}
double relative_error_of_simulated(double measured, double simulated) {
  return std::abs(measured - simulated) / std::abs(simulated);
}

std::optional<double> ComparisonRow::error_pct() const {
  if (!simulated || measured == 0.0) return std::nullopt;  // Table 2's 0: the needle went through the clod
  return 100.0 * relative_error_of_measured(measured, *simulated);
}

namespace {

constexpr int kBlocks[] = {50, 90, 130};
// The paper's text: 39.0 deg measured, 41.0 deg simulated at the optimum, 5.1 % (docs/source-study.md).
constexpr double kStackingPaperSimulatedDeg = 41.0, kStackingPaperErrorPct = 5.1;

std::string block_condition(int block_mm) { return fmt::format("block {} mm", block_mm); }
std::string depth_condition(int block_mm, int depth_mm) { return fmt::format("block {} mm, depth {} mm", block_mm, depth_mm); }

}  // namespace

std::vector<ComparisonRow> paper_rows(const std::filesystem::path& dir) {
  std::vector<ComparisonRow> rows;
  rows.push_back({"stacking", "stacking_angle_deg", "", kStackingAngleMeasuredDeg, kStackingPaperSimulatedDeg, std::nullopt,
                  kStackingPaperErrorPct});
  const support::CsvTable t2 = support::read_csv(dir / "table2_firmness_vs_depth.csv");
  const std::size_t depth = t2.column("depth_mm");
  for (std::size_t r = 0; r < t2.row_count(); ++r)
    for (int block : kBlocks) {
      const double measured = t2.number(r, t2.column(fmt::format("block_{}mm_kPa", block)));
      rows.push_back({"table2", "firmness_kPa", depth_condition(block, static_cast<int>(t2.number(r, depth))), measured,
                      std::nullopt, std::nullopt, std::nullopt});
    }
  const support::CsvTable t12 = support::read_csv(dir / "table12_firmness_validation.csv");
  for (std::size_t r = 0; r < t12.row_count(); ++r)
    rows.push_back({"table12", "firmness_30mm_kPa",
                    block_condition(static_cast<int>(t12.number(r, t12.column("block_size_mm")))),
                    t12.number(r, t12.column("measured_kPa")), t12.number(r, t12.column("simulated_kPa")), std::nullopt,
                    t12.number(r, t12.column("relative_error_pct"))});
  const support::CsvTable t13 = support::read_csv(dir / "table13_field_vs_simulation.csv");
  for (std::size_t r = 0; r < t13.row_count(); ++r)
    rows.push_back({"table13", t13.rows[r][t13.column("quantity")].text, "field run",
                    t13.number(r, t13.column("measured")), t13.number(r, t13.column("simulated")), std::nullopt,
                    t13.number(r, t13.column("error_pct"))});
  return rows;
}

namespace {

// The row's simulated value from repeated runs: their mean, count and (two or more) sample SD.
void set_repeats(ComparisonRow& row, const std::vector<double>& runs) {
  namespace stats = boost::math::statistics;
  row.simulated = stats::mean(runs);
  row.simulated_runs = runs.size();
  if (runs.size() > 1) row.simulated_sd = std::sqrt(stats::sample_variance(runs));
}

}  // namespace

void fill_simulated(std::vector<ComparisonRow>& rows, const SimulatedValues& v) {
  for (ComparisonRow& row : rows) {
    if (row.table == "stacking" && !v.stacking_angles_deg.empty()) {
      const auto& a = v.stacking_angles_deg;
      set_repeats(row, a);
      if (a.size() > 1) {  // the repeated seeds' spread in the condition too
        const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
        row.condition = fmt::format("mean of {} runs, sd {:.2f} deg, range {:.1f}-{:.1f}", a.size(), *row.simulated_sd,
                                    *lo, *hi);
      }
    }
    std::vector<double> repeats;  // every run's value for this row
    for (const auto& [block, by_depth] : v.firmness_kPa)
      for (const auto& [depth, kPa] : by_depth) {
        if (row.table == "table2" && row.condition == depth_condition(block, depth)) repeats.push_back(kPa);
        if (row.table == "table12" && depth == 30 && row.condition == block_condition(block)) repeats.push_back(kPa);
      }
    if (!repeats.empty()) set_repeats(row, repeats);
    if (row.table == "table13") {
      const std::vector<double>* runs = nullptr;
      if (row.quantity == "flatness_unleveled_seedbed_mm") runs = &v.flatness_before_mm;
      if (row.quantity == "flatness_after_finishing_mm") runs = &v.flatness_after_mm;
      if (row.quantity == "firmness_at_50mm_kPa") runs = &v.firmness_50mm_kPa;
      if (runs && !runs->empty()) set_repeats(row, *runs);
    }
  }
}

std::string comparison_table(const std::vector<ComparisonRow>& rows) {
  auto cell = [](const std::optional<double>& v, const char* format) {
    return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
  };
  std::string out = fmt::format("{:<9} {:<30} {:<26} {:>10} {:>10} {:>8} {:>10} {:>8} {:>8} {:>4}\n", "table", "quantity",
                                "condition", "measured", "paper sim", "paper %", "rollsim", "sd", "error %", "runs");
  for (const ComparisonRow& r : rows)
    out += fmt::format("{:<9} {:<30} {:<26} {:>10.4g} {:>10} {:>8} {:>10} {:>8} {:>8} {:>4}\n", r.table, r.quantity,
                       r.condition, r.measured, cell(r.paper_simulated, "{:.4g}"), cell(r.paper_error_pct, "{:.1f}"),
                       cell(r.simulated, "{:.4g}"), cell(r.simulated_sd, "{:.3g}"), cell(r.error_pct(), "{:.1f}"),
                       r.simulated_runs > 0 ? std::to_string(r.simulated_runs) : std::string("-"));
  out += "error % = |measured - simulated| / measured x 100, as the paper prints its errors (docs/lab.md); rollsim is "
         "the mean of the runs, sd their sample SD\n";
  return out;
}

std::vector<FirmnessCurveCheck> firmness_curve_checks(const std::vector<ComparisonRow>& rows) {
  std::vector<FirmnessCurveCheck> out;
  for (int block : kBlocks) {
    FirmnessCurveCheck c;
    c.block_mm = block;
    double ss = 0.0;
    std::optional<double> at10, at30;
    for (const ComparisonRow& r : rows) {
      if (r.table != "table2" || !r.simulated) continue;
      for (int depth : {5, 10, 20, 30, 50}) {
        if (r.condition != depth_condition(block, depth)) continue;
        ++c.points;
        c.runs = std::max(c.runs, r.simulated_runs);
        ss += (*r.simulated - r.measured) * (*r.simulated - r.measured);
        if (depth == 10) at10 = r.simulated;
        if (depth == 30) at30 = r.simulated;
        if (depth == 50) c.firmness_50mm_kPa = r.simulated;
        if (r.simulated_sd && *r.simulated != 0.0)
          c.worst_standard_error_pct =
              std::max(c.worst_standard_error_pct, 100.0 * *r.simulated_sd / std::sqrt(static_cast<double>(r.simulated_runs)) /
                                                       std::abs(*r.simulated));
      }
    }
    if (c.points == 0) continue;
    c.rmse_kPa = std::sqrt(ss / static_cast<double>(c.points));
    if (at10 && at30 && *at10 > 0) c.ratio_30_to_10 = *at30 / *at10;
    out.push_back(c);
  }
  return out;
}

std::string firmness_curve_checks_text(const std::vector<FirmnessCurveCheck>& checks) {
  std::string out;
  for (const FirmnessCurveCheck& c : checks) {
    out += fmt::format("firmness curve, block {} mm: {} depths, {} runs, RMSE {:.1f} kPa", c.block_mm, c.points, c.runs,
                       c.rmse_kPa);
    if (c.ratio_30_to_10) out += fmt::format(", f(30)/f(10) {:.2f}", *c.ratio_30_to_10);
    if (c.firmness_50mm_kPa) out += fmt::format(", f(50) {:.1f} kPa", *c.firmness_50mm_kPa);
    if (c.runs > 1) out += fmt::format(", largest standard error {:.1f} % of its mean", c.worst_standard_error_pct);
    out += "\n";
  }
  return out;
}

}  // namespace rollsim::lab
