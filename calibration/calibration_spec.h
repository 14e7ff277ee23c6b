#pragma once
// A CAL file: everything `rollsim calibrate` needs to take a scene from parameter ranges to calibrated
// values against one measured response, as a sequence of stages (optional screening, optional steepest
// ascent, then a response-surface design). docs/calibration.md documents every key.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/designs/design_central_composite.h"
#include "calibration/fitting/model_terms.h"
#include "calibration/fitting/target_optimization.h"

namespace rollsim::calibration {

struct CalibrationFactor {
  std::string name;       // column name in designs and reports
  std::string scene_key;  // the scene key it sets (`--set KEY=value`)
  double low = 0.0;       // coded -1 of the first stage
  double high = 0.0;      // coded +1
};

struct ScreeningStage {
  std::string design = "plackett_burman";  // plackett_burman | fractional_factorial | full_factorial
  int runs = 0;                            // Plackett-Burman size (0: smallest that fits)
  std::vector<std::string> generators;     // fractional factorial (empty: the textbook ones for `fraction`)
  int fraction = 1;
  int centre_points = 0;
  int replicates = 1;                      // the whole design run this many times, each run at its own seed
  double significance = 0.05;              // factors with p below this stay active
};

enum class PathOrigin { centre, low, high };

struct SteepestAscentStage {
  int points = 5;                          // runs on the path, origin included
  double step = 0.5;                       // coded step of the factor with the largest effect
  PathOrigin origin = PathOrigin::centre;
};

struct ResponseSurfaceStage {
  std::string design = "central_composite";  // central_composite | box_behnken | full_factorial
  AlphaChoice alpha;
  int centre_points = 5;
  int levels = 3;                            // for full_factorial
  int replicates = 1;                        // the whole design run this many times, each run at its own seed
  ModelOrder model = ModelOrder::quadratic;
};

// One condition the calibrated values are verified at (the paper's Table 12: each clod size), with its own
// measured target; its sets are given to its runs on top of the calibration's.
struct VerifyCondition {
  std::string name;                        // a folder name: letters, digits, '_' and '-'
  std::map<std::string, std::string> sets; // scene key -> value
  double target = 0.0;
};

// One measured point of a curve the calibration also fits as a whole (beyond the paper: every depth of
// Table 2, not only 30 mm): a response key of the runs, its measured value and the scale of its weight.
struct CurvePoint {
  std::string key;      // in summary.json, e.g. lab.firmness_kPa_at_depth_mm.10
  std::string name;     // column name (default: the key with '.' -> '_')
  double target = 0.0;
  double sd = 1.0;      // residuals are divided by it (response units): equal sd is least squares in those units
};

struct CalibrationSpec {
  std::filesystem::path file;              // the CAL file (paths below are relative to its folder)
  std::string name;
  std::string description;
  std::filesystem::path scene;
  std::string response_key;                // in summary.json
  std::string response_name;               // column name
  double target = 0.0;
  double target_sd = 0.0;
  std::map<std::string, std::string> fixed_sets;  // scene key -> value for every run
  std::string seed_key = "seed";
  std::int64_t base_seed = 1;
  int jobs = 1;
  std::vector<CalibrationFactor> factors;
  std::optional<ScreeningStage> screening;
  std::optional<SteepestAscentStage> steepest_ascent;
  ResponseSurfaceStage response_surface;
  SearchRegion region = SearchRegion::cube;
  int alternatives = 5;
  int verify_replicates = 3;
  std::vector<VerifyCondition> verify_conditions;  // empty: the scene as it is, against target
  std::vector<CurvePoint> curve_points;  // empty: no whole-curve fit
  int bootstrap_replicates = 1000;
  std::uint64_t bootstrap_seed = 1;
};

// Parses and checks a CAL file; every error names file, line and key.
CalibrationSpec read_calibration_spec(const std::filesystem::path& path);

}  // namespace rollsim::calibration
