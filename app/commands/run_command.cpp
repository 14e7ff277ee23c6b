// rollsim run SCENE.yaml [-o DIR] [--set key.path=value ...] [--threads T]
// rollsim run --resume DIR [--threads T]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "app/command_registry.h"
#include "app/run_driver.h"
#include "app/yaml_document.h"

namespace {

void add_run_command(CLI::App& root) {
  auto* run = root.add_subcommand("run", "Run a scene: DEM with walls, output to DIR/run.h5 (+ run.xdmf) and DIR/summary.json");
  auto options = std::make_shared<rollsim::app::RunOptions>();
  auto* scene = run->add_option("scene", options->scene_file, "Scene file (YAML, docs/scene-format.md)");
  auto* output = run->add_option("-o,--output", options->output_dir, "Output folder (default: out/<scene name>)");
  auto* set = run->add_option("--set", options->overrides, "Override a scene key: key.path=value (repeatable)")
                  ->allow_extra_args(false);
  run->add_option("--threads", options->threads, "OpenMP threads (0: the OpenMP default)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  auto* resume = run->add_option("--resume", options->resume_dir,
                                 "Go on with the run in DIR from its last checkpoint (docs/robustness.md)");
  resume->excludes(scene)->excludes(output)->excludes(set);
  run->callback([options, scene, resume] {
    if (scene->count() == 0 && resume->count() == 0)
      throw rollsim::app::CommandFailure{"run: give a scene file, or --resume DIR"};
    rollsim::app::RunResult result;
    try {
      result = rollsim::app::run_scene(*options);
    } catch (const rollsim::app::SceneError& e) {
      throw rollsim::app::CommandFailure{e.what()};
    } catch (const rollsim::app::RunInterrupted& e) {
      // 128 + signal, as a shell reports a run killed by it
      throw rollsim::app::CommandFailure{e.what(), 128 + e.signal()};
    }
    const auto& s = result.summary;
    std::cout << fmt::format(
        "{}: {} particles, {} steps, {:.4g} s simulated in {:.3g} s ({}), final kinetic energy {:.4g} J\n",
        (result.output_dir / "summary.json").string(), s["particles"].get<std::int64_t>(),
        s["steps"].get<std::int64_t>(), s["simulated_time_s"].get<double>(), s["wall_time_s"].get<double>(),
        s["stop_reason"].get<std::string>(), s["kinetic_energy_J"].get<double>());
  });
}

const rollsim::app::CommandRegistration registration{"run", &add_run_command};

}  // namespace
