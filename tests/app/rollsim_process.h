#pragma once
// The real rollsim executable as a child process that a test can signal or kill mid-run (rollsim_cli.h runs
// it to the end): started in a working folder with OMP_NUM_THREADS=1, its stdout and stderr to a file there.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace rollsim::test {

class RollsimProcess {
 public:
  RollsimProcess(const std::vector<std::string>& args, const std::filesystem::path& working_dir,
                 const std::filesystem::path& log) {
    const std::string exe = std::string(ROLLSIM_BINARY_DIR) + "/rollsim";
    std::vector<std::string> argv_text{exe};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    pid_ = ::fork();
    if (pid_ == 0) {
      std::vector<char*> argv;
      for (auto& a : argv_text) argv.push_back(a.data());
      argv.push_back(nullptr);
      if (::chdir(working_dir.c_str()) != 0) ::_exit(126);
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) ::_exit(126);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::setenv("OMP_NUM_THREADS", "1", 1);
      ::execv(exe.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~RollsimProcess() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }

  // Polls (every 2 ms) until the condition holds or the process has exited; true if it holds.
  bool wait_for(const std::function<bool()>& condition, double timeout_s = 120.0) {
    const auto t0 = std::chrono::steady_clock::now();
    while (!condition()) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return condition();
      }
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }

  void signal(int sig) {
    if (!exited_) ::kill(pid_, sig);
  }
  // Waits for the process to end; its exit code, 128 + signal when a signal ended it.
  int wait() {
    if (!exited_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      exited_ = true;
      exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    return exit_code_;
  }
  bool exited() const { return exited_; }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
};

}  // namespace rollsim::test
