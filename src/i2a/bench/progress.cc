#include "i2a/bench/progress.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace i2a::bench {
namespace {

// a terminal line is redrawn at most this often: faster episodes would only make it flicker
constexpr double kTerminalRefreshSeconds = 0.1;

std::string Printf(const char* format, double a, double b = 0) {
  char text[64];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

// two significant digits at least, so that slow writers (0.05 episodes/s) do not show 0.0
std::string FormatRate(double per_second) {
  return Printf(per_second >= 10 ? "%.0f" : per_second >= 1 ? "%.1f" : "%.2f", per_second);
}

bool SameCounts(const ProgressCounts& a, const ProgressCounts& b) {
  return a.done == b.done && a.total == b.total && a.succeeded == b.succeeded;
}

}  // namespace

std::string FormatDuration(double seconds) {
  long s = std::lround(std::max(seconds, 0.0));
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return Printf("%.0f min %02.0f s", s / 60, s % 60);
  return Printf("%.0f h %02.0f min", s / 3600, (s % 3600) / 60);
}

std::string FormatProgress(const ProgressCounts& c, double elapsed_seconds) {
  std::string line =
      "bench: " + std::to_string(c.done) + "/" + std::to_string(c.total) + " episodes";
  if (c.done == 0) return line;
  double per_second = c.done / std::max(elapsed_seconds, 1e-3);
  line += Printf(", %.1f%% success, ", 100.0 * c.succeeded / c.done) + FormatRate(per_second) +
          " episodes/s, ";
  if (c.done >= c.total) return line + "done in " + FormatDuration(elapsed_seconds);
  return line + FormatDuration((c.total - c.done) / per_second) + " left";
}

double ProgressMeter::SteadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

ProgressMeter::ProgressMeter(std::ostream& out, ProgressStyle style, double interval_seconds,
                             Clock clock)
    : out_(out),
      style_(style),
      interval_(interval_seconds),
      clock_(std::move(clock)),
      start_(clock_()) {}

ProgressMeter::~ProgressMeter() { Finish(); }

void ProgressMeter::Update(const ProgressCounts& counts) {
  if (counts.total == 0) return;  // nothing to run: nothing to watch
  counts_ = counts;
  updated_ = true;
  double now = clock_();
  double wait = style_ == ProgressStyle::kTerminal ? kTerminalRefreshSeconds : interval_;
  // a terminal shows the start at once; a log gets its first line after one interval
  double since = last_print_ < 0 ? (style_ == ProgressStyle::kTerminal ? wait : now - start_)
                                 : now - last_print_;
  if (since >= wait) Print(now);
}

void ProgressMeter::Finish() {
  if (finished_ || !updated_) return;
  finished_ = true;
  if (last_print_ < 0 || !SameCounts(counts_, printed_)) Print(clock_());
  if (style_ == ProgressStyle::kTerminal) out_ << "\n";
  out_.flush();
}

void ProgressMeter::Print(double now) {
  std::string line = FormatProgress(counts_, now - start_);
  if (style_ == ProgressStyle::kTerminal) {
    size_t width = line.size();
    if (width < line_width_) line.append(line_width_ - width, ' ');
    line_width_ = width;
    out_ << "\r" << line;
  } else {
    out_ << line << "\n";
  }
  out_.flush();
  last_print_ = now;
  printed_ = counts_;
}

}  // namespace i2a::bench
