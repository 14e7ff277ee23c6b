#include "calibration/sweeps/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "support/atomic_file.h"
#include "support/input_error.h"

extern char** environ;

namespace rollsim::calibration {

namespace {

std::vector<char*> c_argv(const std::vector<std::string>& argv) {
  std::vector<char*> out;
  for (const auto& a : argv) out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

// This process's environment with `overrides` ("NAME=value") replacing or adding their names' entries.
std::vector<std::string> environment_with(const std::vector<std::string>& overrides) {
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const auto name = entry.substr(0, entry.find('='));
    const bool replaced = std::any_of(overrides.begin(), overrides.end(), [&](const std::string& o) {
      return o.compare(0, name.size() + 1, name + "=") == 0;
    });
    if (!replaced) out.push_back(entry);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

pid_t spawn_with_output(const std::vector<std::string>& argv, const std::string& output_path, int open_flags,
                        const std::vector<std::string>& environment = {}) {
  if (argv.empty()) throw support::InputError("spawn: empty command");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output_path.c_str(), open_flags, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  auto args = c_argv(argv);
  const std::vector<std::string> env_entries = environment_with(environment);  // no overrides: environ's copy
  auto env = c_argv(env_entries);
  pid_t pid = 0;
  const int error = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw support::InputError(fmt::format("cannot start '{}': {}", argv[0], std::strerror(error)));
  return pid;
}

// Signal-safe registry: a fixed table of atomics, since a handler may not allocate or lock.
constexpr std::size_t max_children = 1024;
std::array<std::atomic<pid_t>, max_children> children{};
struct sigaction previous_int {};
struct sigaction previous_term {};
std::atomic<int> guards{0};

extern "C" void forward_signal(int signal) {
  for (auto& child : children) {
    const pid_t pid = child.load();
    if (pid > 0) kill(pid, SIGTERM);
  }
  // Then die of the same signal, so the parent shell sees the usual status.
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigaction(signal, &fallback, nullptr);
  raise(signal);
}

}  // namespace

pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log_path,
                   const std::vector<std::string>& environment) {
  return spawn_with_output(argv, log_path.string(), O_WRONLY | O_CREAT | O_APPEND, environment);
}

std::optional<int> poll_exit(pid_t pid) {
  int status = 0;
  pid_t done = 0;
  do {
    done = waitpid(pid, &status, WNOHANG);
  } while (done < 0 && errno == EINTR);
  if (done == 0) return std::nullopt;
  if (done < 0) return 127;  // not our child any more: count it as failed to start
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

CapturedRun run_captured(const std::vector<std::string>& argv) {
  std::string name = (std::filesystem::temp_directory_path() / "rollsim-capture-XXXXXX").string();
  const int fd = mkstemp(name.data());
  if (fd < 0) throw support::InputError(fmt::format("cannot create a temporary file: {}", std::strerror(errno)));
  close(fd);
  CapturedRun run;
  try {
    const pid_t pid = spawn_with_output(argv, name, O_WRONLY | O_TRUNC);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    run.output = support::read_text_file(name);
  } catch (...) {
    unlink(name.c_str());
    throw;
  }
  unlink(name.c_str());
  return run;
}

ChildGuard::ChildGuard() {
  if (guards.fetch_add(1) == 0) {
    struct sigaction action {};
    action.sa_handler = forward_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int);
    sigaction(SIGTERM, &action, &previous_term);
  }
}

ChildGuard::~ChildGuard() {
  if (guards.fetch_sub(1) == 1) {
    sigaction(SIGINT, &previous_int, nullptr);
    sigaction(SIGTERM, &previous_term, nullptr);
  }
}

void ChildGuard::add(pid_t pid) {
  for (auto& child : children) {
    pid_t empty = 0;
    if (child.compare_exchange_strong(empty, pid)) return;
  }
}

void ChildGuard::remove(pid_t pid) {
  for (auto& child : children) {
    pid_t expected = pid;
    if (child.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace rollsim::calibration
