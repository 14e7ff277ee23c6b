// rollsim run SCENE.yaml [-o DIR] [--set key.path=value ...] [--threads T]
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
  run->add_option("scene", options->scene_file, "Scene file (YAML, docs/scene-format.md)")->required();
  run->add_option("-o,--output", options->output_dir, "Output folder (default: out/<scene name>)");
  run->add_option("--set", options->overrides, "Override a scene key: key.path=value (repeatable)")
      ->allow_extra_args(false);
  run->add_option("--threads", options->threads, "OpenMP threads (0: the OpenMP default)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  run->callback([options] {
    rollsim::app::RunResult result;
    try {
      result = rollsim::app::run_scene(*options);
    } catch (const rollsim::app::SceneError& e) {
      throw rollsim::app::CommandFailure{e.what()};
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
