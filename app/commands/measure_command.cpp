// rollsim measure DIR [--scene SCENE.yaml] [--set measure.KEY=VALUE ...]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "app/command_registry.h"
#include "app/measure_again.h"
#include "app/yaml_document.h"
#include "support/input_error.h"
#include "dem/io/io_error.h"

namespace {

void add_measure_command(CLI::App& root) {
  auto* measure = root.add_subcommand(
      "measure", "Measure a finished run again from its final state, with the scene's measure section as it is now");
  auto options = std::make_shared<rollsim::app::MeasureAgainOptions>();
  measure->add_option("dir", options->run_dir, "The run's folder (summary.json and its output.state_file)")->required();
  measure->add_option("--scene", options->scene_file, "Scene file (default: the one the run's summary.json names)");
  measure->add_option("--set", options->overrides,
                      "measure.KEY=VALUE on top of the scene's measure section (e.g. more penetrometer points); "
                      "repeatable, applied after the run's own overrides");
  measure->callback([options] {
    nlohmann::json lab;
    try {
      lab = rollsim::app::measure_again(*options);
    } catch (const rollsim::support::InputError& e) {  // the scene, the state file, a summary.json that is not JSON
      throw rollsim::app::CommandFailure{e.what()};
    }
    std::cout << fmt::format("{}: lab measured again\n{}\n", (options->run_dir / "summary.json").string(), lab.dump(2));
  });
}

const rollsim::app::CommandRegistration registration{"measure", &add_measure_command};

}  // namespace
