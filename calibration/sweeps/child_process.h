#pragma once
// Child processes for the sweep: each simulator run is its own process (a crash or a leak in one run
// cannot take the sweep down, and the sweep never links the physics). posix_spawn, not system(): no shell
// between us and the run, so arguments need no quoting and the pid we hold is the run's own.
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rollsim::calibration {

// Starts argv[0] (looked up on PATH when it has no '/') with stdin from /dev/null and stdout and stderr
// appended to log_path, in this process's environment with the `environment` entries ("NAME=value") set over it.
// Throws support::InputError when it cannot be started.
pid_t spawn_logged(const std::vector<std::string>& argv, const std::filesystem::path& log_path,
                   const std::vector<std::string>& environment = {});

// The exit status if the child has ended (then it is reaped), nothing while it runs. A child killed by a
// signal reports 128 + signal, as a shell does.
std::optional<int> poll_exit(pid_t pid);

// Runs to completion and returns exit status and everything it wrote to stdout and stderr.
struct CapturedRun {
  int status = 0;
  std::string output;
};
CapturedRun run_captured(const std::vector<std::string>& argv);

// While alive, SIGINT and SIGTERM sent to this process are passed on to every registered child and then
// take their default effect, so that stopping a sweep stops its runs instead of orphaning them.
class ChildGuard {
 public:
  ChildGuard();
  ~ChildGuard();
  ChildGuard(const ChildGuard&) = delete;
  ChildGuard& operator=(const ChildGuard&) = delete;

  static void add(pid_t pid);
  static void remove(pid_t pid);
};

}  // namespace rollsim::calibration
