#pragma once
// Wall-clock time of a stage, for the timings a result reports (never
// compared between runs: docs/testing.md).

#include <chrono>

namespace tg {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  // Seconds since the construction or the last restart.
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

}  // namespace tg
