// rollsim: command-line entry point. Subcommands live in app/commands/, one file each.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <exception>
#include <iostream>

#include "app/command_registry.h"
#include "rollsim_version.h"

int main(int argc, char** argv) {
  CLI::App app{"rollsim: DEM of tilled clay soil coupled to Bullet dynamics of seedbed finishing rollers"};
  app.set_version_flag("--version", std::string("rollsim ") + ROLLSIM_VERSION);
  app.require_subcommand(1);

  auto& table = rollsim::app::command_table();
  std::sort(table.begin(), table.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& entry : table) entry.add(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const rollsim::app::CommandFailure& failure) {
    std::cerr << "rollsim: error: " << failure.message << "\n";
    return failure.exit_code;
  } catch (const std::exception& e) {
    std::cerr << "rollsim: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
