#include "calibration/sweeps/sweep_runner.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <thread>

#include "calibration/sweeps/child_process.h"
#include "calibration/sweeps/summary_lookup.h"
#include "calibration/sweeps/threads_per_run.h"

namespace rollsim::calibration {

void finish_summary(const SweepPlan& plan, SweepSummary& summary) {
  const auto outcomes = collect_rows(plan);
  summary.rows = static_cast<int>(plan.rows.size());
  summary.finished = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i].state == RowState::finished) {
      ++summary.finished;
    } else if (outcomes[i].state == RowState::failed) {
      summary.failures.push_back(fmt::format("{}: {}", plan.rows[i].name, outcomes[i].message));
    }
  }
  summary.results = write_results(plan, outcomes);
}

SweepSummary run_sweep_local(const SweepPlan& plan) {
  using clock = std::chrono::steady_clock;
  SweepSummary summary;
  std::deque<std::size_t> pending;
  const auto before = collect_rows(plan);
  for (std::size_t i = 0; i < before.size(); ++i) {
    // A run with a summary is finished even when a response is missing from it: rerunning would not
    // help, the --response key is what needs fixing (finish_summary reports it).
    if (before[i].state == RowState::pending) {
      pending.push_back(i);
    } else {
      ++summary.finished_before;
    }
  }
  spdlog::info("sweep: {} rows, {} already finished, {} to run, {} at a time", plan.rows.size(), summary.finished_before,
               pending.size(), plan.spec.jobs);
  // each run's share of the cores, unless the user gave the runs a thread count (calibration/sweeps/threads_per_run.h)
  std::vector<std::string> run_environment;
  if (const auto threads = omp_threads_for_runs(plan.spec.jobs)) {
    run_environment.push_back("OMP_NUM_THREADS=" + *threads);
    spdlog::info("sweep: each run with {} OpenMP thread(s), {} core(s) for {} at a time (OMP_NUM_THREADS overrides)",
                 *threads, available_cores(), plan.spec.jobs);
  }
  // A response key the runs cannot produce is refused at once, not after the whole batch: from a finished row's
  // summary when there is one, else from the first row, run alone before the others start.
  bool responses_checked = plan.spec.responses_checked;
  for (std::size_t i = 0; i < before.size() && !responses_checked; ++i) {
    const auto file = plan.rows[i].dir / "summary.json";
    if (before[i].state == RowState::pending || !std::filesystem::exists(file)) continue;
    check_responses(read_summary(file), plan.spec.responses, file.string());
    responses_checked = true;
  }

  struct Running {
    pid_t pid;
    std::size_t row;
    clock::time_point start;
  };
  std::vector<Running> running;
  std::vector<std::string> run_failures;
  const ChildGuard guard;
  while (!pending.empty() || !running.empty()) {
    // until the responses are checked, one run at a time
    const int slots = responses_checked ? plan.spec.jobs : 1;
    while (!pending.empty() && static_cast<int>(running.size()) < slots) {
      const SweepRow& row = plan.rows[pending.front()];
      pending.pop_front();
      prepare_row(row);
      const pid_t pid = spawn_logged(row.argv, row.dir / row_log_name(), run_environment);
      ChildGuard::add(pid);
      running.push_back({pid, static_cast<std::size_t>(row.number - 1), clock::now()});
      ++summary.ran;
    }
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      const auto status = poll_exit(it->pid);
      if (!status) {
        ++it;
        continue;
      }
      ChildGuard::remove(it->pid);
      const SweepRow& row = plan.rows[it->row];
      const double seconds = std::chrono::duration<double>(clock::now() - it->start).count();
      const bool has_summary = std::filesystem::exists(row.dir / "summary.json");
      if (has_summary) {
        spdlog::info("sweep: {} finished in {:.1f} s", row.name, seconds);
        if (!responses_checked) {
          const auto file = row.dir / "summary.json";
          check_responses(read_summary(file), plan.spec.responses, file.string());  // throws: nothing else runs
          responses_checked = true;
        }
        // results.csv grows with every finished row (written whole and renamed), so that a sweep of hours shows,
        // and can be committed with, what it has so far
        write_results(plan, collect_rows(plan));
      } else {
        spdlog::warn("sweep: {} failed: exit status {}, no summary.json (see {})", row.name, *status,
                     (row.dir / row_log_name()).string());
        run_failures.push_back(fmt::format("{}: exit status {} without summary.json (see {})", row.name, *status,
                                           (row.dir / row_log_name()).string()));
      }
      it = running.erase(it);
      reaped = true;
    }
    // Runs last seconds to hours: polling every 20 ms costs nothing and needs no SIGCHLD plumbing.
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  finish_summary(plan, summary);
  summary.failures.insert(summary.failures.begin(), run_failures.begin(), run_failures.end());
  return summary;
}

}  // namespace rollsim::calibration
