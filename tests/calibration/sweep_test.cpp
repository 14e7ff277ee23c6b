// The sweep against the fake runner: rows become runs with the right --set values and seeds, N run at
// once, a killed sweep resumes without rerunning finished rows, failures are reported and retried, and
// results.csv holds what the runs wrote.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <fstream>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "support/csv_table.h"
#include "support/input_error.h"
#include "calibration/sweeps/sweep_runner.h"
#include "calibration/sweeps/threads_per_run.h"
#include "sweep_fixture.h"

namespace rollsim::calibration {
namespace {

using Sweep = sweep_testing::ScratchDir;

std::string design_rows(int rows) {
  std::string csv = "run,point_type,mu_s,mu_r,mu_s_coded\n";
  for (int r = 1; r <= rows; ++r) {
    csv += fmt::format("{},factorial,{:.2f},{:.2f},0\n", r, 0.1 * r, 0.05 * (r % 3));
  }
  return csv;
}

int count_summaries(const std::filesystem::path& out) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out / "runs")) {
    n += std::filesystem::exists(entry.path() / "summary.json");
  }
  return n;
}

TEST_F(Sweep, RowsBecomeRunsWithTheirSettingsSeedsAndResponses) {
  const auto scene_path = scene({{"pile.angle_deg", "100 * mu_s + 10 * materials_soil_rolling_friction + seed"}});
  SweepSpec s = spec(scene_path, design_rows(4), 2);
  s.scene_keys = {{"mu_r", "materials.soil.rolling_friction"}};
  s.base_seed = 1000;
  s.fixed_sets = {"duration_s=0.5"};
  const SweepPlan plan = plan_sweep(s);
  ASSERT_EQ(plan.factor_columns, (std::vector<std::string>{"mu_s", "mu_r"}));
  const auto& argv = plan.rows[1].argv;
  const std::vector<std::string> tail(argv.begin() + 1, argv.end());
  // paths as a user types them, relative to the working directory, so that the runs' summaries name no folder
  // of this machine
  const auto cwd = std::filesystem::current_path();
  EXPECT_EQ(tail, (std::vector<std::string>{"run", scene_path.lexically_proximate(cwd).generic_string(), "-o",
                                            plan.rows[1].dir.lexically_proximate(cwd).generic_string(), "--set",
                                            "duration_s=0.5", "--set", "mu_s=0.20", "--set",
                                            "materials.soil.rolling_friction=0.10", "--set", "seed=1001"}));
  const SweepSummary summary = run_sweep_local(plan);
  EXPECT_EQ(summary.finished, 4);
  EXPECT_TRUE(summary.failures.empty());
  const support::CsvTable results = support::read_csv(summary.results);
  ASSERT_EQ(results.row_count(), 4u);
  for (std::size_t r = 0; r < 4; ++r) {
    const double mu_s = results.number(r, results.column("mu_s"));
    const double mu_r = results.number(r, results.column("mu_r"));
    const double seed = results.number(r, results.column("seed"));
    EXPECT_EQ(seed, 1000.0 + static_cast<double>(r));
    // The mapped scene key reached the run, and the nested summary's dotted key reached the results.
    EXPECT_NEAR(results.number(r, results.column("angle_deg")), 100 * mu_s + 10 * mu_r + seed, 1e-9);
  }
}

TEST_F(Sweep, RunsJobsRowsAtOnce) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "mu_s"}}, 0.4), design_rows(6), 3);
  run_sweep_local(plan_sweep(s));
  // Replay the start/end log (appended in time order) for the largest number of runs alive together.
  int alive = 0, most = 0;
  for (const auto& [event, row] : events()) most = std::max(most, alive += event == "start" ? 1 : -1);
  EXPECT_EQ(most, 3);
  EXPECT_EQ(events().size(), 12u);
}

// Each run of `--jobs N` gets its share of the cores as OMP_NUM_THREADS (cores / N, at least 1), so that N runs'
// OpenMP threads do not outnumber the cores; a thread count the user set is what every run gets.
TEST(ThreadsPerRun, EachRunGetsItsShareOfTheCoresAndAtLeastOne) {
  EXPECT_EQ(threads_per_run(2, 2), 1);
  EXPECT_EQ(threads_per_run(16, 3), 5);
  EXPECT_EQ(threads_per_run(2, 4), 1);
  EXPECT_EQ(threads_per_run(8, 1), 8);
  EXPECT_EQ(threads_per_run(8, 0), 8);
}

TEST_F(Sweep, EachRunGetsItsShareOfTheCoresUnlessTheUserSetIt) {
  const char* before = std::getenv("OMP_NUM_THREADS");
  const std::string kept = before ? before : "";
  ::unsetenv("OMP_NUM_THREADS");
  const auto threads_of_runs = [&](const std::string& out) {
    SweepSpec s = spec(scene({{"pile.angle_deg", "ENVIRON[\"OMP_NUM_THREADS\"] + 0"}}), design_rows(2), 2);
    s.out_dir = path(out);
    const support::CsvTable results = support::read_csv(run_sweep_local(plan_sweep(s)).results);
    std::set<double> seen;
    for (std::size_t r = 0; r < results.row_count(); ++r) seen.insert(results.number(r, results.column("angle_deg")));
    return seen;
  };
  EXPECT_EQ(threads_of_runs("shared"), (std::set<double>{static_cast<double>(threads_per_run(available_cores(), 2))}));
  ::setenv("OMP_NUM_THREADS", "3", 1);
  EXPECT_EQ(threads_of_runs("own"), (std::set<double>{3.0}));
  if (before) ::setenv("OMP_NUM_THREADS", kept.c_str(), 1); else ::unsetenv("OMP_NUM_THREADS");
}

TEST_F(Sweep, KilledSweepResumesWithoutRerunningFinishedRows) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "10 * mu_s"}}, 0.3), design_rows(8), 2);
  const SweepPlan plan = plan_sweep(s);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Its own process group, so that one kill takes the sweep and its runs at once, like a crash.
    setpgid(0, 0);
    run_sweep_local(plan);
    _exit(0);
  }
  setpgid(child, child);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!std::filesystem::exists(plan.spec.out_dir / "runs") || count_summaries(plan.spec.out_dir) < 3) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the sweep made no progress";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(-child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let the killed group settle
  std::set<std::string> finished;
  for (const auto& row : plan.rows) {
    if (std::filesystem::exists(row.dir / "summary.json")) finished.insert(row.name);
  }
  ASSERT_GE(finished.size(), 3u);
  ASSERT_LT(finished.size(), 8u) << "the sweep ended before it was interrupted";
  // results.csv grew with the finished rows before the kill (the last two may have ended unreaped)
  ASSERT_TRUE(std::filesystem::exists(plan.spec.out_dir / "results.csv"));
  EXPECT_GE(support::read_csv(plan.spec.out_dir / "results.csv").row_count() + 2, finished.size());

  const SweepSummary resumed = run_sweep_local(plan_sweep(s));
  EXPECT_EQ(resumed.finished_before, static_cast<int>(finished.size()));
  EXPECT_EQ(resumed.ran, 8 - static_cast<int>(finished.size()));
  EXPECT_EQ(resumed.finished, 8);
  const auto started = starts();
  for (const auto& row : plan.rows) {
    if (finished.count(row.name)) {
      EXPECT_EQ(started.at(row.name), 1) << row.name << " was finished and must not run again";
    } else {
      EXPECT_GE(started.at(row.name), 1) << row.name;
    }
  }
  const support::CsvTable results = support::read_csv(resumed.results);
  ASSERT_EQ(results.row_count(), 8u);
  for (std::size_t r = 0; r < 8; ++r) {
    EXPECT_NEAR(results.number(r, results.column("angle_deg")), 10 * results.number(r, results.column("mu_s")), 1e-9);
  }
}

TEST_F(Sweep, FailedRowsAreReportedLeftOutAndRetriedOnResume) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "mu_s"}}, 0.0, 0.0, "mu_s > 0.25"), design_rows(4), 2);
  const SweepSummary first = run_sweep_local(plan_sweep(s));
  EXPECT_EQ(first.finished, 2);
  ASSERT_EQ(first.failures.size(), 2u);
  EXPECT_NE(first.failures[0].find("exit status 3"), std::string::npos) << first.failures[0];
  EXPECT_EQ(support::read_csv(first.results).row_count(), 2u);
  // The model is fixed; the resumed sweep runs only the two failed rows.
  scene({{"pile.angle_deg", "mu_s"}});
  const SweepSummary second = run_sweep_local(plan_sweep(s));
  EXPECT_EQ(second.finished_before, 2);
  EXPECT_EQ(second.ran, 2);
  EXPECT_EQ(second.finished, 4);
  EXPECT_TRUE(second.failures.empty());
}

// A response key the runs do not write is refused after the first run, before the rest of the batch starts, with the
// keys a run does write; a second attempt refuses it from that run's summary without running anything.
TEST_F(Sweep, MissingResponseIsRefusedAfterTheFirstRunNamingTheKeysThatExist) {
  SweepSpec s = spec(scene({{"pile.other", "mu_s"}, {"pile.count", "3"}}), design_rows(6), 3);
  try {
    run_sweep_local(plan_sweep(s));
    FAIL() << "a missing response key was not refused";
  } catch (const support::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("response 'pile.angle_deg' is not in the runs' summary"), std::string::npos) << what;
    EXPECT_NE(what.find("pile.other"), std::string::npos) << what;
    EXPECT_NE(what.find("pile.count"), std::string::npos) << what;
    EXPECT_NE(what.find("row-0001"), std::string::npos) << what;  // the summary it looked in
  }
  EXPECT_EQ(starts().size(), 1u) << "only the first row may run";
  EXPECT_EQ(starts().at("row-0001"), 1);
  EXPECT_THROW(run_sweep_local(plan_sweep(s)), support::InputError);
  EXPECT_EQ(starts().size(), 1u);
  EXPECT_EQ(starts().at("row-0001"), 1);  // not run again
}

// When the caller has found the response keys in the scene's plan (rollsim's own sweep and calibrate compile the
// scene first), the first run need not go alone: the batch starts `jobs` runs at once. Without it the first run
// ends before the second starts.
TEST_F(Sweep, ResponsesCheckedBeforehandLetTheFirstRunsStartTogether) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "mu_s"}}, 0.3), design_rows(4), 2);
  run_sweep_local(plan_sweep(s));
  auto log = events();
  ASSERT_GE(log.size(), 3u);
  EXPECT_EQ(log[0], std::make_pair(std::string("start"), std::string("row-0001")));
  EXPECT_EQ(log[1], std::make_pair(std::string("end"), std::string("row-0001")));  // alone: it shows the keys

  std::filesystem::remove_all(s.out_dir);
  std::filesystem::remove(path("invocations.log"));
  s.responses_checked = true;
  run_sweep_local(plan_sweep(s));
  log = events();
  ASSERT_GE(log.size(), 2u);
  EXPECT_EQ(log[0].first, "start");
  EXPECT_EQ(log[1].first, "start");  // rows 1 and 2 together
}

TEST_F(Sweep, ReplicateRowsGetDistinctSeedsAndSoDifferentResponses) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "40"}}, 0.0, 1.0),
                     "run,point_type,mu_s\n1,centre,0.5\n2,centre,0.5\n3,centre,0.5\n", 3);
  const SweepSummary summary = run_sweep_local(plan_sweep(s));
  const support::CsvTable results = support::read_csv(summary.results);
  const auto seeds = results.numbers(results.column("seed"));
  const auto angles = results.numbers(results.column("angle_deg"));
  EXPECT_EQ(std::set<double>(seeds.begin(), seeds.end()).size(), 3u);
  EXPECT_EQ(std::set<double>(angles.begin(), angles.end()).size(), 3u);
}

TEST_F(Sweep, ResumingWithOtherSettingsIsRefused) {
  SweepSpec s = spec(scene({{"pile.angle_deg", "mu_s"}}), design_rows(2), 1);
  run_sweep_local(plan_sweep(s));
  s.base_seed = 77;
  EXPECT_THROW(plan_sweep(s), support::InputError);
}

TEST_F(Sweep, ASweepMovedWithItsSceneResumesWithoutRerunningAndRecordsNoAbsolutePath) {
  // a calibration committed run by run resumes from another checkout: row.json holds the scene and the row's
  // folder relative to the sweep's folder
  std::filesystem::create_directories(path("checkout"));
  std::filesystem::rename(scene({{"pile.angle_deg", "10 * mu_s"}}), path("checkout") / "scene.yaml");
  SweepSpec s = spec(path("checkout") / "scene.yaml", design_rows(3), 1);
  s.out_dir = path("checkout") / "sweep";
  const SweepSummary first = run_sweep_local(plan_sweep(s));
  ASSERT_EQ(first.finished, 3);
  std::ifstream record(path("checkout") / "sweep" / "runs" / "row-0002" / "row.json");
  std::stringstream text;
  text << record.rdbuf();
  EXPECT_NE(text.str().find("\"../scene.yaml\""), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"runs/row-0002\""), std::string::npos) << text.str();
  EXPECT_EQ(text.str().find(dir_.string()), std::string::npos) << text.str();

  std::filesystem::rename(path("checkout"), path("elsewhere"));
  s.scene = path("elsewhere") / "scene.yaml";
  s.out_dir = path("elsewhere") / "sweep";
  const SweepSummary resumed = run_sweep_local(plan_sweep(s));
  EXPECT_EQ(resumed.finished_before, 3);
  EXPECT_EQ(resumed.ran, 0);
  EXPECT_EQ(resumed.finished, 3);
  for (const auto& [row, count] : starts()) EXPECT_EQ(count, 1) << row;
}

}  // namespace
}  // namespace rollsim::calibration
