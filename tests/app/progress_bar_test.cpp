#include "app/progress_bar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace rollsim::app {
namespace {

// A clock the test moves by hand.
struct ManualClock {
  double now = 100.0;  // any origin: only differences matter
  ProgressBar::Clock function() {
    return [this] { return now; };
  }
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

ProgressOptions log_lines() {
  ProgressOptions options;
  options.terminal = false;
  return options;
}

TEST(ProgressBar, LogLineShowsPercentTimeStepRateAndEta) {
  ManualClock clock;
  std::ostringstream out;
  ProgressBar bar(out, 0, 5000, 0.5, log_lines(), clock.function());
  clock.now += 8.0;
  bar.update(2000, 0.2);  // 2000 steps in 8 s: 250 steps/s, 3000 left: 12 s
  EXPECT_EQ(out.str(), "progress 40% t=0.200 s step 2000/5000 250 steps/s ETA 12 s\n");
}

TEST(ProgressBar, LogsEachTenPercentOnce) {
  ManualClock clock;
  std::ostringstream out;
  ProgressBar bar(out, 0, 5000, 0.5, log_lines(), clock.function());
  for (int step = 1; step <= 5000; ++step) {
    clock.now += 0.001;
    bar.update(step, step * 1e-4);
  }
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 10u) << out.str();
  for (std::size_t i = 0; i < lines.size(); ++i)
    EXPECT_EQ(lines[i].rfind("progress " + std::to_string(10 * (i + 1)) + "% ", 0), 0u) << lines[i];
  EXPECT_EQ(lines[3], "progress 40% t=0.200 s step 2000/5000 1000 steps/s ETA 3 s");
  bar.finish(5000, 0.5);
  EXPECT_EQ(lines_of(out.str()).back(), "progress 100% t=0.500 s step 5000/5000 1000 steps/s done in 5 s");
}

TEST(ProgressBar, SlowRunsStillLogEveryMinute) {
  ManualClock clock;
  std::ostringstream out;
  ProgressBar bar(out, 0, 1000, 1.0, log_lines(), clock.function());
  for (int step = 1; step <= 20; ++step) {  // 2 % in 10 minutes: no percent line is due
    clock.now += 30.0;
    bar.update(step, step * 1e-3);
  }
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 10u) << out.str();  // every 60 s
  // 20 steps in 600 s: 30 s a step, 980 steps left.
  EXPECT_EQ(lines.back(), "progress 2% t=0.020 s step 20/1000 0.0333 steps/s ETA 8 h 10 min");
}

TEST(ProgressBar, ResumedRunCountsPercentOfTheRunAndRateOfThisProcess) {
  ManualClock clock;
  std::ostringstream out;
  ProgressBar bar(out, 3000, 5000, 0.5, log_lines(), clock.function());
  clock.now += 2.0;
  bar.update(3400, 0.34);  // first line: 60 % was passed before the resume and does not count
  EXPECT_EQ(out.str(), "");
  clock.now += 2.0;
  bar.update(3500, 0.35);  // 500 steps in 4 s: 125 steps/s, 1500 left: 12 s
  EXPECT_EQ(out.str(), "progress 70% t=0.350 s step 3500/5000 125 steps/s ETA 12 s\n");
}

TEST(ProgressBar, UnknownRateShowsDashes) {
  ManualClock clock;
  std::ostringstream out;
  ProgressOptions options = log_lines();
  options.log_every_s = 1;
  ProgressBar bar(out, 0, 100, 1.0, options, clock.function());
  clock.now += 5;
  bar.update(0, 0.0);  // nothing done yet
  EXPECT_EQ(out.str(), "progress 0% t=0.000 s step 0/100 -- steps/s ETA --\n");
}

TEST(ProgressBar, TerminalRedrawsOneLineAtMostFiveTimesASecond) {
  ManualClock clock;
  std::ostringstream out;
  ProgressOptions options;
  options.terminal = true;
  options.bar_width = 10;
  ProgressBar bar(out, 0, 1000, 0.5, options, clock.function());
  for (int step = 1; step <= 100; ++step) {  // 1 s of wall time in 10 ms steps
    clock.now += 0.01;
    bar.update(step, step * 5e-4);
  }
  const std::string text = out.str();
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 5);  // first update, then every 0.2 s
  const std::string last = text.substr(text.rfind('\r') + 1);
  // Step 81 at 0.81 s: 100 steps/s, 919 left.
  EXPECT_EQ(last, "[----------]   8.1%  t=0.041/0.500 s  step 81/1000  100 steps/s  ETA 9 s");
  bar.finish(1000, 0.5);
  const std::string done = out.str().substr(text.size());
  EXPECT_EQ(done.back(), '\n');
  EXPECT_NE(done.find("[##########] 100.0%"), std::string::npos) << done;
  EXPECT_NE(done.find("done in 1 s"), std::string::npos) << done;
}

TEST(ProgressBar, TerminalPadsAShorterLineOverALongerOne) {
  ManualClock clock;
  std::ostringstream out;
  ProgressOptions options;
  options.terminal = true;
  ProgressBar bar(out, 0, 100, 1.0, options, clock.function());
  clock.now += 10;
  bar.update(1, 0.01);  // 0.1 steps/s: ETA "16 min 30 s"
  clock.now += 10;
  bar.update(99, 0.99);  // ETA "0 s": shorter
  const std::string text = out.str();
  const std::size_t second = text.rfind('\r');
  EXPECT_EQ(text.size() - second, second);  // both redraws have the same width
  EXPECT_NE(text.find("ETA 16 min 30 s"), std::string::npos) << text;
}

TEST(ProgressBar, FinishShortOfTheEndSaysStopped) {
  ManualClock clock;
  std::ostringstream out;
  ProgressBar bar(out, 0, 100, 1.0, log_lines(), clock.function());
  clock.now += 75;
  bar.finish(50, 0.5);
  EXPECT_EQ(out.str(), "progress 50% t=0.500 s step 50/100 0.667 steps/s stopped after 1 min 15 s\n");
}

TEST(ProgressBar, DurationFormat) {
  EXPECT_EQ(format_duration(0), "0 s");
  EXPECT_EQ(format_duration(12.4), "12 s");
  EXPECT_EQ(format_duration(59.6), "1 min 00 s");
  EXPECT_EQ(format_duration(65), "1 min 05 s");
  EXPECT_EQ(format_duration(3599.4), "59 min 59 s");
  EXPECT_EQ(format_duration(3725), "1 h 02 min");
  EXPECT_EQ(format_duration(3 * 3600 + 59 * 60 + 45), "4 h 00 min");
  EXPECT_EQ(format_duration(-1), "--");
}

TEST(ProgressBar, SimulatedTimeShowsAThousandthOfTheRun) {
  ManualClock clock;
  for (const auto& [end_s, expected] : std::vector<std::pair<double, std::string>>{
           {0.05, "t=0.0123 s"}, {0.5, "t=0.012 s"}, {10.0, "t=0.01 s"}, {60.0, "t=0.0 s"}, {5000.0, "t=0 s"}}) {
    std::ostringstream out;
    ProgressBar bar(out, 0, 10, end_s, log_lines(), clock.function());
    bar.finish(10, 0.0123);
    EXPECT_NE(out.str().find(" " + expected + " "), std::string::npos) << end_s << ": " << out.str();
  }
}

}  // namespace
}  // namespace rollsim::app
