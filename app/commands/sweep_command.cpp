// rollsim sweep SCENE.yaml --design D.csv --response KEY ... [--jobs N] [--scheduler slurm]: one run of the
// scene per design row, resumable (see docs/calibration.md).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "app/calibration_plan_check.h"
#include "app/commands/calibration_cli.h"
#include "calibration/sweeps/sweep_runner.h"

namespace {

namespace cal = rollsim::calibration;
namespace cli = rollsim::app::calibration_cli;

struct SweepOptions {
  std::string scene;
  std::string design;
  std::string out = "sweep";
  std::vector<std::string> responses;
  std::vector<std::string> factors;
  std::vector<std::string> maps;  // COLUMN=scene.key
  std::vector<std::string> sets;
  std::string seed_key = "seed";
  long long base_seed = 1;
  int jobs = 1;
  cli::ExecutionOptions execution;
};

void add_sweep_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("sweep", "Run a scene once per design row (parallel, resumable, or on Slurm)");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("scene", o->scene, "Scene YAML passed to `rollsim run`")->required()->check(CLI::ExistingFile);
  cmd->add_option("--design", o->design, "Design CSV (e.g. from `rollsim doe`)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--response", o->responses, "KEY[=COLUMN] to collect from each summary.json (dotted path; repeatable)")
      ->required();
  cmd->add_option("-o,--output", o->out, "Sweep directory: runs/row-NNNN/ and results.csv")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Runs at once (Slurm: the array's throttle)")->capture_default_str();
  cmd->add_option("--factors", o->factors, "Design columns to pass (default: all but run, std_order, point_type, seed "
                                           "and *_coded)")
      ->delimiter(',');
  cmd->add_option("--map", o->maps, "COLUMN=scene.key when a column is not named after its scene key (repeatable)");
  cmd->add_option("--set", o->sets, "key=value given to every run (repeatable)");
  cmd->add_option("--seed-key", o->seed_key, "Scene key of the packing seed")->capture_default_str();
  cmd->add_option("--base-seed", o->base_seed, "Row n runs with seed BASE + n - 1 (unless the design has a seed column)")
      ->capture_default_str();
  cli::add_execution_options(*cmd, o->execution);
  cmd->callback([o] {
    cli::run_reporting_input_errors([&] {
      cal::SweepSpec spec;
      spec.scene = o->scene;
      spec.design = o->design;
      spec.out_dir = o->out;
      spec.factors = o->factors;
      for (const auto& map : o->maps) {
        const auto eq = map.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == map.size()) {
          throw rollsim::support::InputError(fmt::format("--map '{}': expected COLUMN=scene.key", map));
        }
        spec.scene_keys[map.substr(0, eq)] = map.substr(eq + 1);
      }
      spec.fixed_sets = o->sets;
      for (const auto& r : o->responses) spec.responses.push_back(cal::parse_response_column(r));
      spec.seed_key = o->seed_key;
      spec.base_seed = o->base_seed;
      spec.runner = o->execution.runner_path();
      spec.jobs = o->jobs;
      // run by rollsim itself: the scene compiled and the response keys found among what its runs write, before
      // any run starts (a --runner may run something else, which only its first run can tell)
      if (o->execution.runner.empty()) {
        std::vector<std::string> keys;
        for (const auto& r : spec.responses) keys.push_back(r.key);
        rollsim::app::check_sweep_plan(spec.scene, spec.fixed_sets, keys);
        spec.responses_checked = true;  // so the first run need not go alone
      }
      const cal::SweepPlan plan = cal::plan_sweep(spec);
      const cal::SweepSummary summary = o->execution.slurm() ? cal::run_sweep_slurm(plan, o->execution.slurm_options())
                                                             : cal::run_sweep_local(plan);
      std::cout << fmt::format("sweep: {} of {} rows finished ({} were already, {} started now); results in {}\n",
                               summary.finished, summary.rows, summary.finished_before, summary.ran,
                               summary.results.string());
      if (!summary.failures.empty()) {
        throw rollsim::app::CommandFailure{fmt::format("{} rows failed:\n  {}\nrun the same command again to retry them",
                                                       summary.failures.size(), fmt::join(summary.failures, "\n  "))};
      }
      if (summary.finished < summary.rows) {
        throw rollsim::app::CommandFailure{"rows are still queued on Slurm; run the same command again to gather them",
                                           2};
      }
    });
  });
}

const rollsim::app::CommandRegistration registration{"sweep", &add_sweep_command};

}  // namespace
