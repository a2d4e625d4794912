#pragma once

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace uavsim::sim {

// The wall time of many short calls (a cascade update takes about 0.2 us): their mean and
// maximum in microseconds. It reads the processor's time-stamp counter where that counts at a
// constant rate (an invariant TSC), a few nanoseconds a read, where steady_clock costs 20 to
// 30 ns under a hypervisor's clock: a tenth of what it times. The counter's rate is taken
// against steady_clock over the timer's life, so there is nothing to calibrate beforehand.
class StepTimer {
 public:
  StepTimer();

  std::uint64_t start() const { return ticks(); }
  void stop(std::uint64_t started) {
    const std::uint64_t took = ticks() - started;
    sum_ += took;
    if (took > max_) max_ = took;
    ++count_;
  }

  std::int64_t count() const { return count_; }
  double mean_us() const;  // 0 before the first stop
  double max_us() const;

 private:
  std::uint64_t ticks() const {
#if defined(__x86_64__) || defined(__i386__)
    if (tsc_) return __rdtsc();
#endif
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now().time_since_epoch())
                                          .count());
  }
  double usPerTick() const;

  bool tsc_;  // whether ticks are the time-stamp counter's (else steady_clock's nanoseconds)
  std::chrono::steady_clock::time_point wall_start_;
  std::uint64_t ticks_start_ = 0;
  std::uint64_t sum_ = 0;
  std::uint64_t max_ = 0;
  std::int64_t count_ = 0;
};

}  // namespace uavsim::sim
