#pragma once

#include <cstdint>

namespace uavsim::sim {

// When a stage that runs at rate_hz samples, in physics steps: sample k falls on step
// ceil(k physics_hz / rate_hz), in integers. Summing a floating period instead drifts and,
// now and then, skips a step (an 11 ms gap at 100 Hz).
class RateClock {
 public:
  RateClock(int physics_hz, int rate_hz) : physics_hz_(physics_hz), rate_hz_(rate_hz) {}

  // Whether step n is due a sample; counts the sample when it is.
  bool due(std::int64_t n) {
    if (n < stepOfSample(samples_)) return false;
    ++samples_;
    return true;
  }

 private:
  std::int64_t stepOfSample(std::int64_t k) const {
    return (k * physics_hz_ + rate_hz_ - 1) / rate_hz_;
  }

  std::int64_t physics_hz_;
  std::int64_t rate_hz_;
  std::int64_t samples_ = 0;
};

}  // namespace uavsim::sim
