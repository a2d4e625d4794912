#include "sim/base/step_timer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace uavsim::sim {
namespace {

// Whichever clock it reads, its microseconds are steady_clock's: a sleep of 3 ms timed
// twice measures at least 3000 us each time (a sleep never ends early), far below a second.
TEST(StepTimer, MeasuresASleepInMicroseconds) {
  StepTimer timer;
  EXPECT_EQ(timer.count(), 0);
  EXPECT_EQ(timer.mean_us(), 0.0);
  for (int i = 0; i < 2; ++i) {
    const std::uint64_t started = timer.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    timer.stop(started);
  }
  EXPECT_EQ(timer.count(), 2);
  // The counter's rate is taken over the timer's life, which spans the sleeps: a tolerance
  // of a microsecond covers the reads at either end.
  EXPECT_GE(timer.mean_us(), 3000.0 - 1.0);
  EXPECT_GE(timer.max_us(), timer.mean_us());
  EXPECT_LT(timer.max_us(), 1e6);
}

}  // namespace
}  // namespace uavsim::sim
