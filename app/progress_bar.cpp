#include "app/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

namespace rollsim::app {

namespace {

std::string printf_string(const char* format, double a) {
  char text[64];
  std::snprintf(text, sizeof text, format, a);
  return text;
}

std::string rate_text(double steps_per_s) {
  if (steps_per_s <= 0) return "-- steps/s";
  return printf_string(steps_per_s >= 100 ? "%.0f steps/s" : "%.3g steps/s", steps_per_s);
}

std::string eta_text(double eta_s) { return eta_s < 0 ? "ETA --" : "ETA " + format_duration(eta_s); }

}  // namespace

ProgressOptions progress_options_for_stderr() {
  ProgressOptions options;
  options.terminal = ::isatty(STDERR_FILENO) == 1;
  return options;
}

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const auto s = static_cast<long long>(std::llround(seconds));
  char text[48];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
  } else {
    const long long minutes = (s + 30) / 60;
    std::snprintf(text, sizeof text, "%lld h %02lld min", minutes / 60, minutes % 60);
  }
  return text;
}

double ProgressBar::steady_clock_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ProgressBar::ProgressBar(std::ostream& out, std::int64_t first_step, std::int64_t last_step, double end_time_s,
                         ProgressOptions options, Clock clock)
    : out_(out),
      first_step_(first_step),
      last_step_(std::max(last_step, first_step)),
      end_time_s_(end_time_s),
      options_(options),
      clock_(std::move(clock)),
      start_s_(clock_()),
      last_output_s_(start_s_) {
  last_logged_bucket_ = options_.log_every_percent > 0 && last_step_ > 0
                            ? static_cast<long long>(std::floor(100.0 * static_cast<double>(first_step_) /
                                                                static_cast<double>(last_step_) / options_.log_every_percent))
                            : 0;
  // Decimals down to a thousandth of the run or finer: t=0.200 s of 0.5 s, t=12.0 s of 60 s.
  const double magnitude = end_time_s > 0 ? std::ceil(std::log10(end_time_s)) : 0.0;
  time_decimals_ = static_cast<int>(std::clamp(3.0 - magnitude, 0.0, 9.0));
}

ProgressBar::Figures ProgressBar::figures(std::int64_t step, double now) const {
  Figures f{};
  f.fraction = last_step_ > 0 ? std::clamp(static_cast<double>(step) / static_cast<double>(last_step_), 0.0, 1.0) : 1.0;
  const double elapsed = now - start_s_;
  const auto done = static_cast<double>(step - first_step_);
  f.steps_per_s = elapsed > 0 && done > 0 ? done / elapsed : 0.0;
  f.eta_s = f.steps_per_s > 0 ? static_cast<double>(std::max<std::int64_t>(last_step_ - step, 0)) / f.steps_per_s : -1.0;
  return f;
}

std::string ProgressBar::sim_time(double time_s, bool with_end) const {
  char text[64];
  if (with_end)
    std::snprintf(text, sizeof text, "t=%.*f/%.*f s", time_decimals_, time_s, time_decimals_, end_time_s_);
  else
    std::snprintf(text, sizeof text, "t=%.*f s", time_decimals_, time_s);
  return text;
}

std::string ProgressBar::log_line(std::int64_t step, double time_s, const Figures& f, const std::string& tail) const {
  char head[64];
  std::snprintf(head, sizeof head, "progress %d%% ", static_cast<int>(std::floor(100.0 * f.fraction)));
  return head + sim_time(time_s, false) + " step " + std::to_string(step) + "/" + std::to_string(last_step_) + " " +
         rate_text(f.steps_per_s) + " " + tail;
}

std::string ProgressBar::bar_line(std::int64_t step, double time_s, const Figures& f, const std::string& tail) const {
  const int width = std::max(options_.bar_width, 1);
  const int filled = static_cast<int>(std::floor(f.fraction * width));
  std::string line = "[";
  line.append(filled, '#').append(width - filled, '-').append("] ");
  line.append(printf_string("%5.1f%%", 100.0 * f.fraction));
  line.append("  ").append(sim_time(time_s, true));
  line.append("  step ").append(std::to_string(step)).append("/").append(std::to_string(last_step_));
  line.append("  ").append(rate_text(f.steps_per_s)).append("  ").append(tail);
  return line;
}

void ProgressBar::draw(std::string line) {
  // Pad with spaces so a shorter line wipes the end of the longer one before it.
  const std::size_t length = line.size();
  if (length < last_bar_length_) line.append(last_bar_length_ - length, ' ');
  last_bar_length_ = length;
  out_ << '\r' << line << std::flush;
  drawn_ = true;
}

void ProgressBar::update(std::int64_t step, double time_s) {
  const double now = clock_();
  if (options_.terminal) {
    if (drawn_ && now - last_output_s_ < options_.redraw_interval_s) return;
    last_output_s_ = now;
    const Figures f = figures(step, now);
    draw(bar_line(step, time_s, f, eta_text(f.eta_s)));
    return;
  }
  const Figures f = figures(step, now);
  const long long bucket =
      options_.log_every_percent > 0 ? static_cast<long long>(std::floor(100.0 * f.fraction / options_.log_every_percent)) : 0;
  const bool percent_due = bucket > last_logged_bucket_;
  const bool time_due = options_.log_every_s > 0 && now - last_output_s_ >= options_.log_every_s;
  if (!percent_due && !time_due) return;
  last_logged_bucket_ = std::max(bucket, last_logged_bucket_);
  last_output_s_ = now;
  out_ << log_line(step, time_s, f, eta_text(f.eta_s)) << '\n' << std::flush;
}

void ProgressBar::finish(std::int64_t step, double time_s) {
  const double now = clock_();
  const Figures f = figures(step, now);
  const std::string summary = (step >= last_step_ ? "done in " : "stopped after ") + format_duration(now - start_s_);
  if (options_.terminal) {
    draw(bar_line(step, time_s, f, summary));
    out_ << '\n' << std::flush;
  } else {
    out_ << log_line(step, time_s, f, summary) << '\n' << std::flush;
  }
}

}  // namespace rollsim::app
