#include "sim/report/svg_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {
namespace {

TEST(Histogram, CountsValuesInNiceBins) {
  // Range 0.1..0.9 in about 4 bins: step 0.2 from 0 to 1.
  const Histogram h = histogram({0.1, 0.2, 0.2, 0.35, 0.9, NAN}, 4);
  ASSERT_EQ(h.edges.size(), 6u);
  for (int i = 0; i <= 5; ++i) EXPECT_NEAR(h.edges[i], 0.2 * i, 1e-12);
  EXPECT_EQ(h.counts, (std::vector<double>{1, 3, 0, 0, 1}));  // 0.2 is in [0.2, 0.4)
}

TEST(Histogram, EqualValuesGetOneBinAroundThem) {
  const Histogram h = histogram({3.0, 3.0, 3.0}, 5);
  double total = 0;
  for (double c : h.counts) total += c;
  EXPECT_EQ(total, 3);
  EXPECT_LE(h.edges.front(), 3.0);
  EXPECT_GE(h.edges.back(), 3.0);
}

TEST(Histogram, NothingToCount) {
  EXPECT_TRUE(histogram({}, 5).counts.empty());
  EXPECT_TRUE(histogram({NAN}, 5).edges.empty());
  EXPECT_THROW(histogram({1.0}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
