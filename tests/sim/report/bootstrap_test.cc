// The bootstrap interval of a difference of medians: deterministic, and exact where
// the definition leaves no spread.
#include "sim/report/bootstrap.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace uavsim::sim {
namespace {

std::vector<double> range(int n, double shift) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(i + shift);
  return v;
}

TEST(MedianTest, OddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_THROW(median({}), std::invalid_argument);
}

// y = x + 5 pair by pair: every paired resample moves both medians by exactly 5.
TEST(BootstrapTest, PairedShiftIsExact) {
  const BootstrapInterval ci = bootstrapMedianDifference(range(99, 0), range(99, 5), true, 500, 1);
  EXPECT_DOUBLE_EQ(ci.lo, 5.0);
  EXPECT_DOUBLE_EQ(ci.hi, 5.0);
}

// Unpaired, the same samples spread around 5: the interval holds it, is not a point,
// and is narrower than the samples' range.
TEST(BootstrapTest, UnpairedShiftHasSpreadAroundTheDifference) {
  const BootstrapInterval ci =
      bootstrapMedianDifference(range(99, 0), range(99, 5), false, 2000, 1);
  EXPECT_LT(ci.lo, 5.0);
  EXPECT_GT(ci.hi, 5.0);
  EXPECT_GT(ci.lo, 5.0 - 30.0);
  EXPECT_LT(ci.hi, 5.0 + 30.0);
}

TEST(BootstrapTest, SameSeedSameIntervalOtherSeedOther) {
  const std::vector<double> x = {1, 4, 2, 8, 5, 7, 3, 9, 6, 0, 11, 2.5};
  const std::vector<double> y = {2, 6, 3, 9, 8, 7, 5, 12, 6, 1, 10, 4};
  const BootstrapInterval a = bootstrapMedianDifference(x, y, false, 1000, 7);
  const BootstrapInterval b = bootstrapMedianDifference(x, y, false, 1000, 7);
  const BootstrapInterval c = bootstrapMedianDifference(x, y, false, 1000, 8);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != c.lo || a.hi != c.hi);
}

TEST(BootstrapTest, ConstantSamplesGiveThePoint) {
  const BootstrapInterval ci = bootstrapMedianDifference({2, 2, 2}, {3.5, 3.5}, false, 100, 1);
  EXPECT_DOUBLE_EQ(ci.lo, 1.5);
  EXPECT_DOUBLE_EQ(ci.hi, 1.5);
}

TEST(BootstrapTest, RefusesBadInput) {
  EXPECT_THROW(bootstrapMedianDifference({}, {1}, false, 10, 1), std::invalid_argument);
  EXPECT_THROW(bootstrapMedianDifference({1}, {1}, false, 0, 1), std::invalid_argument);
  EXPECT_THROW(bootstrapMedianDifference({1, 2}, {1}, true, 10, 1), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
