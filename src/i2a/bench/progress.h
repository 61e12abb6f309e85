// Progress of a running benchmark for the person watching it: episodes done out of the total,
// the success rate so far, episodes per second and the time left. On a terminal it is one line
// rewritten in place ("\r"); elsewhere (a log file, a cluster job's output) a plain line every
// `interval` seconds and one at the end, so that logs stay readable.
//
//   bench::ProgressMeter meter(std::cerr, isatty(2) ? bench::ProgressStyle::kTerminal
//                                                   : bench::ProgressStyle::kLines);
//   meter.Update({.done = 3, .total = 36, .succeeded = 2});   // after each episode
//   meter.Finish();                                           // the last line, ended
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace i2a::bench {

struct ProgressCounts {
  int done = 0, total = 0, succeeded = 0;
};

// "bench: 12/36 episodes, 91.7% success, 3.40 episodes/s, 7 s left" ("done in 10 s" at the end;
// only "bench: 0/36 episodes" before the first one)
std::string FormatProgress(const ProgressCounts& counts, double elapsed_seconds);

// "7 s", "3 min 05 s", "2 h 04 min"
std::string FormatDuration(double seconds);

enum class ProgressStyle { kTerminal, kLines };

// Prints progress lines; not thread-safe (the bench calls it under its results lock).
class ProgressMeter {
 public:
  using Clock = std::function<double()>;  // seconds since any fixed point

  explicit ProgressMeter(std::ostream& out, ProgressStyle style, double interval_seconds = 10,
                         Clock clock = SteadySeconds);
  ~ProgressMeter();  // Finish()
  ProgressMeter(const ProgressMeter&) = delete;
  ProgressMeter& operator=(const ProgressMeter&) = delete;

  void Update(const ProgressCounts& counts);
  // prints the last state if it has not been printed and ends a terminal line; once
  void Finish();

  static double SteadySeconds();

 private:
  void Print(double now);

  std::ostream& out_;
  ProgressStyle style_;
  double interval_;
  Clock clock_;
  double start_;
  double last_print_ = -1;  // when a line was last printed; negative before the first
  ProgressCounts counts_, printed_;
  bool updated_ = false, finished_ = false;
  size_t line_width_ = 0;  // of the line on the terminal, to blank what a shorter one leaves
};

}  // namespace i2a::bench
