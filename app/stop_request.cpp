#include "app/stop_request.h"

namespace rollsim::app {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void note_stop_signal(int sig) { g_signal = sig; }

}  // namespace

StopRequest::StopRequest() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = note_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // file writes in progress are not cut short by the signal
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopRequest::~StopRequest() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int StopRequest::signal() { return g_signal; }

}  // namespace rollsim::app
