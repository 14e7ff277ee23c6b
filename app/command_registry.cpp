#include "app/command_registry.h"

namespace rollsim::app {

std::vector<CommandEntry>& command_table() {
  static std::vector<CommandEntry> table;  // function-local: safe against init-order issues
  return table;
}

CommandRegistration::CommandRegistration(std::string name, std::function<void(CLI::App&)> add) {
  command_table().push_back({std::move(name), std::move(add)});
}

}  // namespace rollsim::app
