#pragma once
// Progress of a long run for the person waiting on it: on a terminal, one line redrawn in place
// (percent, simulated time, step, steps/s, ETA) at most ~5 times a second; in a log file or a batch
// job, where \r redraws would make an unreadable mess, plain lines every N percent or M seconds:
//   progress 40% t=0.200 s step 2000/5000 250 steps/s ETA 12 s
// The clock is injected so that the throttling and the ETA can be tested without waiting.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

namespace rollsim::app {

struct ProgressOptions {
  bool terminal = false;           // true: redraw one line with '\r'; false: append log lines
  double redraw_interval_s = 0.2;  // terminal: wall seconds between redraws (5 Hz)
  double log_every_percent = 10;   // log lines: one each time progress passes a multiple of this
  double log_every_s = 60;         // log lines: and one at least this often (wall seconds)
  int bar_width = 30;              // terminal: characters of the bar
};

// Terminal when stderr is one (isatty), log lines otherwise.
ProgressOptions progress_options_for_stderr();

// "12 s", "3 min 05 s", "2 h 07 min": rounded to the nearest second (minute past an hour).
std::string format_duration(double seconds);

class ProgressBar {
 public:
  using Clock = std::function<double()>;  // monotonic wall time, s

  // Reports steps [first_step, last_step] of a run that ends at simulated time end_time_s.
  // first_step is where this process starts (non-zero for a resumed run): the rate and the ETA
  // count only the steps done here, the percent counts the whole run. The rate clock starts here.
  ProgressBar(std::ostream& out, std::int64_t first_step, std::int64_t last_step, double end_time_s,
              ProgressOptions options, Clock clock = steady_clock_seconds);

  // Call after every step; it only reads the clock unless a line is due.
  void update(std::int64_t step, double time_s);

  // The last line (always written), ending the terminal line: "... done in 1 min 02 s", or
  // "stopped after ..." when step is short of last_step.
  void finish(std::int64_t step, double time_s);

  static double steady_clock_seconds();

 private:
  struct Figures {
    double fraction;      // 0..1 of the whole run
    double steps_per_s;   // this process's average, 0 when unknown
    double eta_s;         // < 0 when unknown
  };
  Figures figures(std::int64_t step, double now) const;
  // `tail` is the ETA while running, the total duration at the end.
  std::string log_line(std::int64_t step, double time_s, const Figures& f, const std::string& tail) const;
  std::string bar_line(std::int64_t step, double time_s, const Figures& f, const std::string& tail) const;
  std::string sim_time(double time_s, bool with_end) const;
  void draw(std::string line);

  std::ostream& out_;
  std::int64_t first_step_;
  std::int64_t last_step_;
  double end_time_s_;
  ProgressOptions options_;
  Clock clock_;
  double start_s_;
  double last_output_s_;
  bool drawn_ = false;
  long long last_logged_bucket_;  // floor(percent / log_every_percent) of the last log line
  std::size_t last_bar_length_ = 0;
  int time_decimals_;
};

}  // namespace rollsim::app
