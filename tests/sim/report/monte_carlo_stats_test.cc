// Wilson interval and percentiles against published and hand-computed values.
#include "sim/report/monte_carlo_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {
namespace {

// Newcombe, "Two-sided confidence intervals for the single proportion: comparison of
// seven methods", Statistics in Medicine 17 (1998), Table I, method 3 (score), 4 d.p.
TEST(WilsonIntervalTest, MatchesNewcombesTable) {
  struct Case {
    long long x, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const auto [lo, hi] = wilsonInterval(c.x, c.n);
    EXPECT_NEAR(lo, c.lo, 5e-5) << c.x << "/" << c.n;
    EXPECT_NEAR(hi, c.hi, 5e-5) << c.x << "/" << c.n;
  }
}

TEST(WilsonIntervalTest, HandComputedEightOfTen) {
  // p = 0.8, z^2 = 3.841459, 1 + z^2/n = 1.384146: centre 0.716740, half 0.226578.
  const auto [lo, hi] = wilsonInterval(8, 10);
  EXPECT_NEAR(lo, 0.490162, 1e-5);
  EXPECT_NEAR(hi, 0.943318, 1e-5);
}

TEST(WilsonIntervalTest, AllSuccessesReachesOneAndIsSymmetricToNone) {
  const auto [lo_all, hi_all] = wilsonInterval(20, 20);
  const auto [lo_none, hi_none] = wilsonInterval(0, 20);
  EXPECT_EQ(hi_all, 1.0);
  EXPECT_EQ(lo_none, 0.0);
  EXPECT_NEAR(lo_all, 1.0 - hi_none, 1e-15);
}

// At p = 1 the bounds' formula gives centre + half = 1 exactly (and 0.9999999999999998
// in floating point before the fix); at p = 0 the lower bound is 0.
TEST(WilsonIntervalTest, UpperBoundIsExactlyOneAtNOfN) {
  for (long long n : {1LL, 7LL, 40LL, 60LL, 200LL, 1000LL, 123457LL}) {
    EXPECT_EQ(wilsonInterval(n, n).second, 1.0) << n;
    EXPECT_EQ(wilsonInterval(0, n).first, 0.0) << n;
  }
  // 60/60: lower bound 60 / (60 + z^2) = 0.939828...
  EXPECT_NEAR(wilsonInterval(60, 60).first, 60.0 / (60.0 + 1.959963984540054 * 1.959963984540054),
              1e-15);
}

// Newcombe (1998), "Interval estimation for the difference between independent
// proportions", Table II, method 10 (score, no continuity correction), 4 d.p.
TEST(NewcombeDifferenceTest, MatchesNewcombesTableMethod10) {
  struct Case {
    long long x1, n1, x2, n2;
    double lo, hi;
  };
  for (const Case& c : {Case{56, 70, 48, 80, 0.0524, 0.3339}, Case{9, 10, 3, 10, 0.1705, 0.8090},
                        Case{6, 7, 2, 7, 0.0582, 0.8062}, Case{5, 56, 0, 29, -0.0381, 0.1926},
                        Case{0, 10, 0, 20, -0.1611, 0.2775}, Case{0, 10, 0, 10, -0.2775, 0.2775},
                        Case{10, 10, 0, 20, 0.6791, 1.0000}, Case{10, 10, 0, 10, 0.6075, 1.0000}}) {
    const auto [lo, hi] = newcombeDifferenceInterval(c.x1, c.n1, c.x2, c.n2);
    EXPECT_NEAR(lo, c.lo, 5e-5) << c.x1 << "/" << c.n1 << " - " << c.x2 << "/" << c.n2;
    EXPECT_NEAR(hi, c.hi, 5e-5) << c.x1 << "/" << c.n1 << " - " << c.x2 << "/" << c.n2;
  }
  // Swapping the samples mirrors the interval.
  const auto [lo, hi] = newcombeDifferenceInterval(48, 80, 56, 70);
  EXPECT_NEAR(lo, -0.3339, 5e-5);
  EXPECT_NEAR(hi, -0.0524, 5e-5);
}

TEST(WilsonIntervalTest, RefusesImpossibleCounts) {
  EXPECT_THROW(wilsonInterval(1, 0), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(-1, 2), std::invalid_argument);
}

// numpy.percentile(..., method="linear") by hand: h = (n - 1) q.
TEST(PercentileTest, LinearInterpolationBetweenOrderStatistics) {
  const std::vector<double> x = {15, 20, 35, 40, 50};
  EXPECT_DOUBLE_EQ(percentile(x, 0.0), 15.0);
  EXPECT_DOUBLE_EQ(percentile(x, 0.4), 29.0);   // h = 1.6: 20 + 0.6 * 15
  EXPECT_DOUBLE_EQ(percentile(x, 0.5), 35.0);   // h = 2
  EXPECT_DOUBLE_EQ(percentile(x, 0.95), 48.0);  // h = 3.8: 40 + 0.8 * 10
  EXPECT_DOUBLE_EQ(percentile(x, 1.0), 50.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.95), 3.85);  // h = 2.85
  EXPECT_DOUBLE_EQ(percentile({7}, 0.95), 7.0);
}

TEST(PercentileTest, RefusesEmptySampleAndQOutsideUnitInterval) {
  EXPECT_THROW(percentile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(percentile({1, 2}, 1.5), std::invalid_argument);
  EXPECT_THROW(percentile({1, 2}, std::nan("")), std::invalid_argument);
}

TEST(MetricStatsTest, TextbookSample) {
  // Sum 40, mean 5, squared deviations 32: sample std sqrt(32/7).
  const MetricStats s = metricStats({9, 2, 5, 4, 7, 4, 5, 4});
  EXPECT_EQ(s.count, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(32.0 / 7.0));
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.p50, 4.5);  // h = 3.5 between 4 and 5
  EXPECT_DOUBLE_EQ(s.p95, 8.3);  // h = 6.65 between 7 and 9
}

TEST(MetricStatsTest, OneValueHasNoSpread) {
  const MetricStats s = metricStats({3.25});
  EXPECT_EQ(s.std, 0.0);
  EXPECT_EQ(s.p95, 3.25);
  EXPECT_THROW(metricStats({}), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
