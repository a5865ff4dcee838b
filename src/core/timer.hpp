#pragma once
// Wall-clock timers for the per-model split of the run time (paper Table 2).
#include <chrono>

#include "core/archive.hpp"

namespace hywave {

class Stopwatch {
 public:
  void start() { t0_ = clock::now(); }
  void stop() { total_ += std::chrono::duration<double>(clock::now() - t0_).count(); }
  double seconds() const { return total_; }
  void serialize(Archive& a) { a(total_); }  // the accumulated time (checkpoints)

 private:
  using clock = std::chrono::steady_clock;
  clock::time_point t0_{};
  double total_ = 0.0;
};

// RAII: times a scope into a Stopwatch.
class ScopedTimer {
 public:
  explicit ScopedTimer(Stopwatch& s) : s_(s) { s_.start(); }
  ~ScopedTimer() { s_.stop(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  Stopwatch& s_;
};

inline double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace hywave
