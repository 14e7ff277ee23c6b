#pragma once
// Runs the real rollsim executable (built before app_tests, at ROLLSIM_BINARY_DIR/rollsim) with its
// stdout and stderr captured, and writes scene files for it.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rollsim::test {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

inline std::string shell_quoted(const std::string& word) {
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// `rollsim ARGS...`, run in `working_dir`; the captured output goes through a file there.
inline CliResult run_rollsim(const std::vector<std::string>& args, const std::filesystem::path& working_dir) {
  const std::filesystem::path log = working_dir / "rollsim_cli_output.txt";
  // appended piece by piece: GCC 12 warns wrongly (-Wrestrict) about "literal" + std::string&&
  std::string command = "cd ";
  command.append(shell_quoted(working_dir.string())).append(" && OMP_NUM_THREADS=1 ");
  command.append(shell_quoted(std::string(ROLLSIM_BINARY_DIR) + "/rollsim"));
  for (const auto& a : args) command.append(" ").append(shell_quoted(a));
  command.append(" > ").append(shell_quoted(log.string())).append(" 2>&1");
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  result.output = text.str();
  std::filesystem::remove(log);
  return result;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace rollsim::test
