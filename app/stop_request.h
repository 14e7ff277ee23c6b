#pragma once
// SIGINT and SIGTERM during `rollsim run`: the handler only sets a flag; the run loop looks at it after every
// step, writes a checkpoint there and stops (RunInterrupted), so that `rollsim run --resume DIR` goes on from
// that step. A second signal while the checkpoint is written is also only noted: the checkpoint is written
// whole or not at all (app/checkpoint.h), and kill -9 is always there for a run that must die now.
#include <csignal>

namespace rollsim::app {

class StopRequest {
 public:
  // Installs the handlers; the destructor puts the previous ones back.
  StopRequest();
  ~StopRequest();
  StopRequest(const StopRequest&) = delete;
  StopRequest& operator=(const StopRequest&) = delete;

  // The signal that asked the run to stop, or 0.
  static int signal();

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace rollsim::app
