#pragma once
// `rollsim calibrate CAL.yaml`: design -> sweep -> fit for each stage of the CAL file, the screening's
// significant factors carried on (the others fixed at their centre, as the paper fixes X7 and X8), the
// steepest-ascent path recentring the region on its run nearest the target, then the response-surface
// fit solved for the target as a level set, a verification sweep at the chosen solution and a Markdown
// report. Every stage's sweep resumes, so an interrupted calibration continues where it stopped.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration/calibration_spec.h"
#include "support/csv_table.h"
#include "calibration/designs/design.h"
#include "calibration/reports/fit_report.h"
#include "calibration/sweeps/slurm_scheduler.h"
#include "calibration/fitting/target_optimization.h"

namespace rollsim::calibration {

struct CalibrationRunOptions {
  std::filesystem::path out_dir;
  std::filesystem::path runner;  // the simulator (rollsim itself) or a wrapper/test stand-in
  int jobs = 0;                  // 0: the CAL file's
  bool responses_checked = false;  // the response keys were found in the scene's plan (SweepSpec::responses_checked)
  bool slurm = false;
  SlurmOptions slurm_options;
};

struct StageResult {
  std::string kind;              // "screening", "steepest_ascent", "response_surface", "verification"
  std::string title;
  std::filesystem::path dir;
  Design design;
  support::CsvTable results;              // the stage sweep's results.csv
  std::optional<FitReport> fit;
  std::vector<std::string> notes;
  std::vector<std::string> plots;  // file names under dir/plots
};

// The runs at one verification condition (spec.verify_conditions), against its own target.
struct ConditionVerification {
  std::string name;
  double target = 0.0;
  std::vector<double> responses;
  double mean = 0.0;
  double sd = 0.0;
  double relative_error_pct = 0.0;  // (mean - target) / target
};

struct VerificationResult {
  std::vector<double> settings;  // real units, every factor (inactive ones at their centre)
  // every verification run; with conditions, the runs of all of them (the paper's 201.6 kPa is the mean of
  // its three clod sizes' measurements)
  std::vector<double> responses;
  double mean = 0.0;
  double sd = 0.0;
  double relative_error_pct = 0.0;  // (mean - target) / target, as the paper's Table 12
  std::vector<ConditionVerification> conditions;  // one per spec.verify_conditions, in their order
};

// The whole-curve fit (spec.curve_points): one quadratic surface per measured point over the last stage's runs,
// and the settings minimising sum ((f_i - y_i) / sd_i)^2 in the same region (calibration/fitting/curve_fit.h).
struct CurvePointFit {
  CurvePoint point;
  double r2 = 0.0, adj_r2 = 0.0, pred_r2 = 0.0;  // of its surface
  double at_level_set = 0.0;    // predicted at the chain's own solution (the single target's)
  double at_curve_fit = 0.0;    // predicted at the curve's minimum
};

struct CurveCalibration {
  std::vector<CurvePointFit> points;
  Eigen::VectorXd coded;           // the minimum, coded as the last stage
  std::vector<double> settings;    // real units, every factor (inactive ones at their centre)
  std::vector<bool> at_bound;      // per active factor
  double objective = 0.0;          // S at the minimum
  double rms_miss = 0.0;           // sqrt(mean (f_i - y_i)^2) there, predicted
  double rms_miss_level_set = 0.0; // the same at the chain's own solution
};

struct CalibrationResult {
  CalibrationSpec spec;
  std::vector<StageResult> stages;
  std::vector<FactorCoding> codings;  // every factor's coding in the last stage
  std::vector<bool> active;
  std::optional<OptimizationReport> optimization;  // of the last stage's fit
  std::optional<VerificationResult> verification;
  std::optional<CurveCalibration> curve;                  // with spec.curve_points
  std::optional<VerificationResult> curve_verification;   // the verification repeated at the curve's minimum
  std::filesystem::path report;
};

CalibrationResult run_calibration(const CalibrationSpec& spec, const CalibrationRunOptions& options);

}  // namespace rollsim::calibration
