#include "sim/report/svg_scale.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace uavsim::sim {
namespace {

TEST(LinearScale, MapsTheDomainOntoTheRangeLinearly) {
  const LinearScale x(0, 10, 100, 300);
  EXPECT_DOUBLE_EQ(x(0), 100);
  EXPECT_DOUBLE_EQ(x(10), 300);
  EXPECT_DOUBLE_EQ(x(5), 200);
  EXPECT_DOUBLE_EQ(x(-1), 80);  // extrapolates: clipping is the plot's business
  EXPECT_DOUBLE_EQ(x.invert(250), 7.5);
  EXPECT_DOUBLE_EQ(x.gain(), 20);
}

TEST(LinearScale, RunsBackwardsForSvgY) {
  const LinearScale y(0, 10, 300, 100);
  EXPECT_DOUBLE_EQ(y(0), 300);
  EXPECT_DOUBLE_EQ(y(2), 260);
  EXPECT_DOUBLE_EQ(y(10), 100);
}

TEST(LinearScale, RejectsAnEmptyOrNonFiniteDomain) {
  EXPECT_THROW(LinearScale(1, 1, 0, 100), std::invalid_argument);
  EXPECT_THROW(LinearScale(2, 1, 0, 100), std::invalid_argument);
  EXPECT_THROW(LinearScale(0, 1.0 / 0.0, 0, 100), std::invalid_argument);
  EXPECT_THROW(LinearScale(0, 1, 5, 5), std::invalid_argument);
}

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(niceTicks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(-3.2, 7.9, 5), (std::vector<double>{-2, 0, 2, 4, 6}));
  EXPECT_EQ(niceTicks(0, 1, 3), (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(niceTicks(0, 1000, 2), (std::vector<double>{0, 500, 1000}));
  const std::vector<double> small = niceTicks(0.013, 0.087, 4);  // raw step 0.0185 -> 0.02
  ASSERT_EQ(small.size(), 4u);
  EXPECT_NEAR(small[0], 0.02, 1e-15);
  EXPECT_NEAR(small[3], 0.08, 1e-15);
  EXPECT_DOUBLE_EQ(niceStep(0.013, 0.087, 4), 0.02);
}

TEST(NiceTicks, RejectsAnEmptyInterval) {
  EXPECT_THROW(niceTicks(1, 1, 5), std::invalid_argument);
  EXPECT_THROW(niceTicks(0, 1, 0), std::invalid_argument);
}

TEST(FormatTick, ShowsAsManyDecimalsAsTheStepNeeds) {
  EXPECT_EQ(formatTick(4, 2), "4");
  EXPECT_EQ(formatTick(0.04, 0.02), "0.04");
  EXPECT_EQ(formatTick(0.06000000000000001, 0.02), "0.06");
  EXPECT_EQ(formatTick(2.5, 2.5), "2.5");
  EXPECT_EQ(formatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(formatTick(-1e-17, 0.5), "0.0");
  EXPECT_EQ(formatTick(-1500, 500), "-1500");
}

TEST(FormatNumber, SignificantDigitsWithoutNegativeZero) {
  EXPECT_EQ(formatNumber(3.14159), "3.142");
  EXPECT_EQ(formatNumber(-0.0), "0");
  EXPECT_EQ(formatNumber(1234567.0, 3), "1.23e+06");
  EXPECT_EQ(formatNumber(0.5), "0.5");
}

TEST(EscapeXml, EscapesEveryCharacterThatEndsTextOrAnAttribute) {
  EXPECT_EQ(escapeXml("<script>alert(\"x\")</script>"),
            "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;");
  EXPECT_EQ(escapeXml("a&b 'c'"), "a&amp;b &#39;c&#39;");
  EXPECT_EQ(escapeXml("tower_1 ü"), "tower_1 ü");  // UTF-8 passes through
}

}  // namespace
}  // namespace uavsim::sim
