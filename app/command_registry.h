#pragma once
// Subcommands of the rollsim executable register themselves here at static-initialisation time,
// so each one lives in its own file under app/commands/ and main.cpp never changes.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rollsim::app {

struct CommandEntry {
  std::string name;                          // subcommand name, e.g. "run"
  std::function<void(CLI::App&)> add;        // adds the subcommand and its callback to the root app
};

std::vector<CommandEntry>& command_table();

// Usage, at namespace scope in a command file:
//   static const rollsim::app::CommandRegistration reg{"doe", &add_doe_command};
struct CommandRegistration {
  CommandRegistration(std::string name, std::function<void(CLI::App&)> add);
};

// Thrown by command callbacks to end the program with a message and a non-zero exit code.
struct CommandFailure {
  std::string message;
  int exit_code = 1;
};

}  // namespace rollsim::app
