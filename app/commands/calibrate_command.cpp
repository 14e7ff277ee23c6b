// rollsim calibrate CAL.yaml [-o DIR]: design, sweep, fit, optimisation and verification chained, with a
// Markdown report (see docs/calibration.md and scenes/calibration/).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "app/calibration_plan_check.h"
#include "app/commands/calibration_cli.h"
#include "calibration/calibration_pipeline.h"

namespace {

namespace cal = rollsim::calibration;
namespace cli = rollsim::app::calibration_cli;

struct CalibrateOptions {
  std::string cal_file;
  std::string out;
  int jobs = 0;
  cli::ExecutionOptions execution;
};

void add_calibrate_command(CLI::App& root) {
  auto* cmd = root.add_subcommand("calibrate", "Calibrate scene parameters against a measured response (CAL file)");
  auto o = std::make_shared<CalibrateOptions>();
  cmd->add_option("cal", o->cal_file, "CAL.yaml")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->out, "Output directory (default: run/calibrate-<CAL file stem>)");
  cmd->add_option("--jobs", o->jobs, "Runs at once (default: the CAL file's `jobs`)");
  cli::add_execution_options(*cmd, o->execution);
  cmd->callback([o] {
    cli::run_reporting_input_errors([&] {
      const cal::CalibrationSpec spec = cal::read_calibration_spec(o->cal_file);
      // run by rollsim itself: the scene compiled and the response keys found among what its runs write, before
      // any run starts (a --runner may run something else, which only its first run can tell)
      cal::CalibrationRunOptions options;
      if (o->execution.runner.empty()) {
        for (const auto& line : rollsim::app::check_calibration_plan(spec)) std::cout << line << "\n";
        options.responses_checked = true;  // so each stage's first run need not go alone
      }
      std::string stem = std::filesystem::path(o->cal_file).stem().string();
      if (const auto dot = stem.find('.'); dot != std::string::npos) stem = stem.substr(0, dot);
      options.out_dir = o->out.empty() ? std::filesystem::path("run") / ("calibrate-" + stem) : std::filesystem::path(o->out);
      options.runner = o->execution.runner_path();
      options.jobs = o->jobs;
      options.slurm = o->execution.slurm();
      options.slurm_options = o->execution.slurm_options();
      const cal::CalibrationResult result = cal::run_calibration(spec, options);
      if (result.verification) {
        std::cout << fmt::format("calibrated {}: verification {} = {:.6g} against the target {} ({:+.1f} %)\n", spec.name,
                                 spec.response_name, result.verification->mean, spec.target,
                                 result.verification->relative_error_pct);
        for (const auto& c : result.verification->conditions)
          std::cout << fmt::format("  at {}: {} = {:.6g} (SD {:.3g}, {} runs) against {} ({:+.1f} %)\n", c.name,
                                   spec.response_name, c.mean, c.sd, c.responses.size(), c.target, c.relative_error_pct);
      }
      if (result.curve)
        std::cout << fmt::format("whole-curve fit of {} points: predicted RMS miss {:.4g} (the level-set solution's {:.4g})\n",
                                 result.curve->points.size(), result.curve->rms_miss, result.curve->rms_miss_level_set);
      if (result.curve_verification) {
        std::cout << fmt::format("  its verification {} = {:.6g} against the target {} ({:+.1f} %)\n", spec.response_name,
                                 result.curve_verification->mean, spec.target, result.curve_verification->relative_error_pct);
        for (const auto& c : result.curve_verification->conditions)
          std::cout << fmt::format("  at {}: {} = {:.6g} (SD {:.3g}, {} runs) against {} ({:+.1f} %)\n", c.name,
                                   spec.response_name, c.mean, c.sd, c.responses.size(), c.target, c.relative_error_pct);
      }
      std::cout << "report: " << result.report.string() << "\n";
    });
  });
}

const rollsim::app::CommandRegistration registration{"calibrate", &add_calibrate_command};

}  // namespace
