#pragma once
// Simulated against measured, the way the source paper reports it: the stacking angle (39.0 deg measured),
// firmness against depth for three clod sizes (Table 2), firmness at 30 mm per clod size (Table 12) and the
// field run (Table 13: flatness before and after, firmness at 50 mm), each row with the measured value,
// the paper's own simulated value, this tool's value when a run gave one, and the relative error.
//
// The relative error: it is usually written |measured - simulated| / simulated, but every error the
// paper prints (Tables 12 and 13, the 5.1 % of the stacking angle) is |measured - simulated| / measured
// (Table 12's 50 mm row: 8.4 / 202.9 = 4.1 %, against 8.4 / 194.5 = 4.3 %). The rows carry both; the
// tables print the paper's (docs/lab.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rollsim::lab {

// The paper's measured stacking angle (section 3.3, four repeats), deg.
inline constexpr double kStackingAngleMeasuredDeg = 39.0;

double relative_error_of_measured(double measured, double simulated);   // |m - s| / |m|, as the paper prints
double relative_error_of_simulated(double measured, double simulated);  // |m - s| / |s|, the usual definition

struct ComparisonRow {
  std::string table;      // "stacking", "table2", "table12", "table13"
  std::string quantity;   // "stacking_angle_deg", "firmness_kPa", "flatness_after_finishing_mm", ...
  std::string condition;  // "block 90 mm, depth 20 mm"; "" when none
  double measured = 0.0;
  std::optional<double> paper_simulated;  // the paper's own EDEM value where it printed one
  std::optional<double> simulated;        // this tool's, from a run
  std::optional<double> paper_error_pct;  // as printed
  // over repeated runs of one condition (seeds, as the paper's four penetrations): simulated is their mean
  std::size_t simulated_runs = 0;
  std::optional<double> simulated_sd = std::nullopt;  // their sample SD, with two runs or more
  // this tool's error, |m - s| / m in percent (nullopt without a simulated value)
  std::optional<double> error_pct() const;
};

// Every row of the paper's data: Table 2 (5 depths x 3 sizes; the 50 mm clod's 0 at 50 mm depth means the
// needle went through it and is kept as printed), Table 12, Table 13 and the stacking angle. paper_dir
// holds the CSVs (data/paper/, the study's tables as the repository carries them). Throws std::runtime_error naming the file for a missing file or
// column.
std::vector<ComparisonRow> paper_rows(const std::filesystem::path& paper_dir);

// Fills `simulated` of the rows this tool measured. Values are by the row's key.
struct SimulatedValues {
  // one angle per stacking run (repeated seeds): the row gets their mean, its condition their spread
  std::vector<double> stacking_angles_deg;
  // one entry per penetration run: (block_mm, [(depth_mm, kPa)]); runs of the same block are repeats, and
  // each row gets their mean and SD
  std::vector<std::pair<int, std::vector<std::pair<int, double>>>> firmness_kPa;
  // the field run, one value per run (repeated bed seeds: each row gets their mean and SD); a run's flatness is the
  // mean over its pin-board lines, its firmness the mean over its penetrometer points
  std::vector<double> flatness_before_mm, flatness_after_mm, firmness_50mm_kPa;
};
void fill_simulated(std::vector<ComparisonRow>& rows, const SimulatedValues& values);

// A fixed-width text table of the rows, the way `rollsim compare` prints it.
std::string comparison_table(const std::vector<ComparisonRow>& rows);

// The firmness curve of one clod size against Table 2, in the terms of the calibration's targets: the RMSE
// over the depths both have (the 50 mm clod's 0 at 50 mm included: the needle must go through), the
// concavity f(30) / f(10) (measured 1.52 to 1.62: at most 2 asks for the measured shape), f(50), and the
// largest standard error of a mean (SD / sqrt(n)) relative to it.
struct FirmnessCurveCheck {
  int block_mm = 0;
  std::size_t points = 0;               // depths with a simulated value
  std::size_t runs = 0;                 // the most repeats at one depth
  double rmse_kPa = 0.0;
  std::optional<double> ratio_30_to_10;
  std::optional<double> firmness_50mm_kPa;
  double worst_standard_error_pct = 0.0;
};
std::vector<FirmnessCurveCheck> firmness_curve_checks(const std::vector<ComparisonRow>& rows);
std::string firmness_curve_checks_text(const std::vector<FirmnessCurveCheck>& checks);

}  // namespace rollsim::lab
