#include "sim/flight/rate_clock.h"

#include <gtest/gtest.h>

#include <vector>

namespace uavsim::sim {
namespace {

std::vector<int> dueSteps(int physics_hz, int rate_hz, int steps) {
  RateClock clock(physics_hz, rate_hz);
  std::vector<int> due;
  for (int n = 0; n < steps; ++n) {
    if (clock.due(n)) due.push_back(n);
  }
  return due;
}

TEST(RateClock, SampleKFallsOnStepCeilOfKTimesThePhysicsRateOverItsRate) {
  EXPECT_EQ(dueSteps(1000, 100, 31), (std::vector<int>{0, 10, 20, 30}));
  // 1000 / 300 is not an integer: ceil(k * 10 / 3) = 0, 4, 7, 10, 14.
  EXPECT_EQ(dueSteps(1000, 300, 15), (std::vector<int>{0, 4, 7, 10, 14}));
  EXPECT_EQ(dueSteps(500, 500, 4), (std::vector<int>{0, 1, 2, 3}));
}

TEST(RateClock, NeverDriftsOverAnHour) {
  // 100 Hz at 1 kHz for an hour: exactly one sample every tenth step, none skipped.
  RateClock clock(1000, 100);
  int samples = 0;
  for (int n = 0; n < 3'600'000; ++n) {
    const bool due = clock.due(n);
    ASSERT_EQ(due, n % 10 == 0) << n;
    samples += due;
  }
  EXPECT_EQ(samples, 360'000);
}

}  // namespace
}  // namespace uavsim::sim
