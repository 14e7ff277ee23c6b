#pragma once
// Runs a sweep's unfinished rows on this machine, `jobs` child processes at a time.
#include "calibration/sweep_plan.h"

namespace rollsim::calibration {

// Starts every pending or failed row (finished rows are never rerun), waits for all, then collects and
// writes OUT/results.csv. Progress goes to the log (spdlog). A run fails when it exits non-zero without
// a summary.json, or writes one without the responses.
SweepSummary run_sweep_local(const SweepPlan& plan);

// Shared by both schedulers: collect, write results, and fill in the summary's end state.
void finish_summary(const SweepPlan& plan, SweepSummary& summary);

}  // namespace rollsim::calibration
