#pragma once

#include <cmath>
#include <cstdint>

namespace uavsim::sim {

// When a periodic part of the flight (control, the logs, clearance, a sensor, re-planning) runs:
// the one schedule of the loop. A step that passes several samples takes one; the next is the
// first after it.
//
// Two forms. Of whole rates: sample k falls on physics step ceil(k physics_hz / rate_hz), in
// integers (summing a floating period instead drifts and, now and then, skips a step: an 11 ms
// gap at 100 Hz). Of a rate in Hz that need not be whole (a range sensor's 7.5 Hz): sample k
// falls on the first step whose time t_s (n / physics_hz) is at or past k / rate_hz, within
// kTolerance_s.
class RateClock {
 public:
  static constexpr double kTolerance_s = 1e-9;

  RateClock(int physics_hz, int rate_hz) : physics_hz_(physics_hz), rate_hz_(rate_hz) {}
  explicit RateClock(double rate_hz) : rate_(rate_hz) {}

  // Whole rates: whether step n is due a sample; counts the sample when it is.
  bool due(std::int64_t n) {
    if (!isDue(n)) return false;
    next_ = n * rate_hz_ / physics_hz_ + 1;  // the first sample whose step is after n
    return true;
  }
  // The same without counting it.
  bool isDue(std::int64_t n) const { return n >= stepOfSample(next_); }

  // A rate in Hz: whether the step at t_s is due a sample; counts the sample when it is.
  bool dueAt(double t_s) {
    if (t_s + kTolerance_s < static_cast<double>(next_) / rate_) return false;
    next_ = static_cast<std::int64_t>(std::floor((t_s + kTolerance_s) * rate_)) + 1;
    return true;
  }

 private:
  std::int64_t stepOfSample(std::int64_t k) const {
    return (k * physics_hz_ + rate_hz_ - 1) / rate_hz_;
  }

  std::int64_t physics_hz_ = 0;
  std::int64_t rate_hz_ = 0;
  double rate_ = 0.0;
  std::int64_t next_ = 0;  // the next sample
};

}  // namespace uavsim::sim
