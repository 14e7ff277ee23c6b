#pragma once
// A sweep: one simulator run per design row, each in its own directory under OUT/runs/, with the row's
// factor values passed as `--set key=value`. The state of a sweep lives entirely in those directories
// (a row is finished iff its summary.json exists, which the simulator writes atomically at the very end),
// so the local runner and the Slurm scheduler share one resume logic: plan, collect what is finished,
// run the rest, collect again.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/csv_table.h"
#include "calibration/sweeps/summary_lookup.h"

namespace rollsim::calibration {

struct SweepSpec {
  std::filesystem::path scene;
  std::filesystem::path design;                   // CSV, e.g. written by `rollsim doe`
  std::filesystem::path out_dir;
  std::vector<std::string> factors;               // design columns to pass; empty: all but the reserved ones
  bool factors_may_be_empty = false;              // true: no column at all may be passed (runs differ by seed only)
  std::map<std::string, std::string> scene_keys;  // design column -> scene key (default: the column name)
  std::vector<std::string> fixed_sets;            // "key=value" given to every run
  std::vector<ResponseColumn> responses;
  std::string seed_key = "seed";                  // scene key of the packing seed
  std::int64_t base_seed = 1;                     // row n gets base_seed + n - 1 (unless the design has a seed column)
  std::filesystem::path runner;                   // executable run as `runner run SCENE -o DIR --set ...`
  int jobs = 1;                                   // runs at once (local) or the array's throttle (Slurm)
  // true: the response keys were found among those the scene's runs write (a dry compile, app/scene_plan.h), so
  // the first run need not go alone to show them (a --runner's own runs can tell only by running)
  bool responses_checked = false;
};

struct SweepRow {
  int number = 0;                  // 1-based position in the design file
  std::string name;                // "row-0001"
  std::int64_t seed = 0;
  std::filesystem::path dir;       // OUT/runs/row-0001
  std::vector<std::string> argv;   // runner and its arguments
};

struct SweepPlan {
  SweepSpec spec;                  // with absolute paths
  support::CsvTable design;
  std::vector<std::string> factor_columns;
  std::vector<SweepRow> rows;
};

// Validates the spec against the design (columns exist, no duplicate scene keys, responses named) and
// refuses to reuse an output directory whose rows were started with other settings. Writes nothing.
SweepPlan plan_sweep(SweepSpec spec);

enum class RowState { finished, failed, pending };

struct RowOutcome {
  RowState state = RowState::pending;
  std::string message;            // why a row failed
  std::vector<double> responses;  // when finished, one per spec.responses
};

// Reads every row's directory. A row with summary.json is finished when all responses are in it and
// failed (with the reason) when one is missing or not a number; a row without one is pending. Only
// pending rows are ever run: a failed one has a finished run and a wrong response key.
std::vector<RowOutcome> collect_rows(const SweepPlan& plan);

// Records a row's arguments in its directory before it runs (what plan_sweep checks on resume).
void prepare_row(const SweepRow& row);

// OUT/results.csv: the design's own columns, the seed, then the responses; finished rows only, in design
// order. Returns its path.
std::filesystem::path write_results(const SweepPlan& plan, const std::vector<RowOutcome>& outcomes);

struct SweepSummary {
  int rows = 0;
  int finished_before = 0;  // found finished when the sweep started (not rerun)
  int ran = 0;              // runs started by this invocation
  int finished = 0;         // finished at the end
  std::vector<std::string> failures;  // "row-0003: exit status 3 (see OUT/runs/row-0003/log.txt)"
  std::filesystem::path results;
};

std::string row_log_name();  // "log.txt"

}  // namespace rollsim::calibration
