#pragma once
// Runs the real rollsim executable (built before app_tests, at ROLLSIM_BINARY_DIR/rollsim) with its
// stdout and stderr captured, and writes scene files for it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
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

// The first Python 3 on the PATH, or Debian's own (a PATH may put another one first), that imports h5py
// (python3-h5py, installed by tools/setup.sh); "" if none.
inline std::string python_with_h5py() {
  for (const char* python : {"python3", "/usr/bin/python3"})
    if (std::system((std::string(python) + " -c 'import h5py' > /dev/null 2>&1").c_str()) == 0) return python;
  return "";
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

// Runs `script` (Python, the file as sys.argv[1]) on `h5_file` with h5py in `working_dir` and expects it to exit 0
// with `expected` in its output; where no Python here has h5py, prints a note and checks nothing.
inline void expect_h5py_prints(const std::filesystem::path& working_dir, const std::string& script,
                               const std::string& h5_file, const std::string& expected) {
  const std::string python = python_with_h5py();
  if (python.empty()) {
    std::printf("[ note ] no python3 with h5py (Debian: python3-h5py): the h5py read is not checked\n");
    return;
  }
  write_text(working_dir / "read_h5py.py", script);
  std::string command = "cd ";
  command.append(shell_quoted(working_dir.string())).append(" && ").append(python).append(" read_h5py.py ");
  command.append(shell_quoted(h5_file)).append(" > h5py.txt 2>&1");
  const int status = std::system(command.c_str());
  const std::string text = read_text(working_dir / "h5py.txt");
  EXPECT_EQ(status, 0) << text;
  EXPECT_NE(text.find(expected), std::string::npos) << "expected '" << expected << "', h5py read: " << text;
}

}  // namespace rollsim::test
