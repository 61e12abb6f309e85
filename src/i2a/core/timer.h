// Wall-clock stopwatch for the per-stage timings episodes report (never for behaviour).
//
//   i2a::Stopwatch sw;
//   ... work ...
//   double ms = sw.ElapsedMs();
#pragma once

#include <chrono>

namespace i2a {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double ElapsedMs() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
        .count();
  }
  void Reset() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace i2a
