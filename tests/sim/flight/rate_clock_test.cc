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

TEST(RateClock, AskingDoesNotCountAndAStepPastSeveralSamplesTakesOne) {
  RateClock clock(1000, 100);
  EXPECT_TRUE(clock.isDue(0));
  EXPECT_TRUE(clock.isDue(0));  // still: asking does not count
  EXPECT_TRUE(clock.due(0));
  EXPECT_FALSE(clock.isDue(9));
  EXPECT_TRUE(clock.isDue(10));
  // Samples 1 .. 3 (steps 10, 20, 30) all passed by step 35: one is taken, the next is step 40.
  EXPECT_TRUE(clock.due(35));
  EXPECT_FALSE(clock.due(36));
  EXPECT_FALSE(clock.due(39));
  EXPECT_TRUE(clock.due(40));
  // Faster than the physics: every step is due once.
  RateClock fast(100, 250);
  for (int n = 0; n < 5; ++n) EXPECT_TRUE(fast.due(n)) << n;
}

TEST(RateClock, ARateInHertzFallsOnTheFirstStepAtOrPastKOverTheRate) {
  // 7.5 Hz at 1 kHz: k / 7.5 s = 0, 133.3.., 266.6.., 400 ms: steps 0, 134, 267, 400.
  RateClock clock(7.5);
  std::vector<int> due;
  for (int n = 0; n <= 400; ++n) {
    if (clock.dueAt(static_cast<double>(n) * 1e-3)) due.push_back(n);
  }
  EXPECT_EQ(due, (std::vector<int>{0, 134, 267, 400}));
  // A time a rounding short of a sample's is due (the tolerance); one that passes several
  // takes one, the next after it.
  RateClock ten(10.0);
  EXPECT_TRUE(ten.dueAt(0.0));
  EXPECT_TRUE(ten.dueAt(0.1 - 1e-12));
  EXPECT_TRUE(ten.dueAt(0.55));  // samples 2 .. 5 passed
  EXPECT_FALSE(ten.dueAt(0.59));
  EXPECT_TRUE(ten.dueAt(0.6));
}

}  // namespace
}  // namespace uavsim::sim
