// Mann-Whitney U and Wilcoxon signed-rank against published examples and the tests'
// definitions.
#include "sim/report/rank_tests.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {
namespace {

// Hollander and Wolfe (1973), p. 69, as in R's ?wilcox.test: W = 35, one-sided exact
// p = 0.1272 (382 of the C(15, 5) = 3003 rank sets have U >= 35), so two-sided 764/3003.
TEST(MannWhitneyUTest, HollanderWolfeExampleExact) {
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const RankTestResult r = mannWhitneyU(x, y);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 35.0);
  EXPECT_NEAR(r.p_value, 764.0 / 3003.0, 1e-12);
  EXPECT_EQ(r.n, 15);
  // Swapped, U is n_x n_y - U and the two-sided p the same.
  const RankTestResult s = mannWhitneyU(y, x);
  EXPECT_DOUBLE_EQ(s.statistic, 50.0 - 35.0);
  EXPECT_NEAR(s.p_value, r.p_value, 1e-12);
}

// With ties: the normal approximation by hand. Pooled midranks give R(x) = 47, so
// U = 47 - 36 = 11; mean 36; variance 72 / 12 (18 - 84 / 272) = 106.41176;
// z = (11 - 36 + 0.5) / 10.31561 = -2.37504; p = 2 (1 - Phi(2.37504)) = 0.0175470.
TEST(MannWhitneyUTest, NormalApproximationWithTies) {
  const RankTestResult r = mannWhitneyU({1, 2, 2, 3, 4, 5, 5, 6}, {3, 4, 5, 6, 6, 7, 8, 9, 9});
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 11.0);
  EXPECT_NEAR(r.z, -2.3750418226802608, 1e-12);
  EXPECT_NEAR(r.p_value, 0.01754696188101205, 1e-12);
}

TEST(MannWhitneyUTest, LargeSamplesUseTheApproximationAndSeparatedSamplesAreSignificant) {
  std::vector<double> x, y;
  for (int i = 0; i < 60; ++i) x.push_back(i), y.push_back(i + 100.5);
  const RankTestResult r = mannWhitneyU(x, y);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 0.0);  // no x above any y
  // z = (0 - 1800 + 0.5) / sqrt(3600 / 12 * 121) = -9.4710
  EXPECT_NEAR(r.z, -1799.5 / std::sqrt(300.0 * 121.0), 1e-12);
  EXPECT_LT(r.p_value, 1e-15);
}

TEST(MannWhitneyUTest, AllTiedGivesPOne) {
  const RankTestResult r = mannWhitneyU({0, 0, 0}, {0, 0});
  EXPECT_DOUBLE_EQ(r.statistic, 3.0);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
}

TEST(MannWhitneyUTest, RefusesEmptyOrNonFinite) {
  EXPECT_THROW(mannWhitneyU({}, {1.0}), std::invalid_argument);
  EXPECT_THROW(mannWhitneyU({1.0}, {std::nan("")}), std::invalid_argument);
}

// Hollander and Wolfe (1973), p. 29, as in R's ?wilcox.test(paired = TRUE): V = 40,
// one-sided exact p = 0.01953 = 10 / 512, so two-sided 20 / 512.
TEST(WilcoxonSignedRankTest, HollanderWolfeExampleExact) {
  const std::vector<double> y = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> x = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const RankTestResult r = wilcoxonSignedRank(x, y);  // d = y - x
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.statistic, 40.0);
  EXPECT_DOUBLE_EQ(r.p_value, 20.0 / 512.0);
  EXPECT_EQ(r.n, 9);
}

// A zero and a tie (two |d| = 5): the normal approximation by hand. d = 15, -7, 5, 20,
// (0 dropped), -9, 17, -12, 5, -10; V = 7 + 1.5 + 9 + 8 + 1.5 = 27 of n = 9; mean 22.5;
// variance 9 * 10 * 19 / 24 - 6 / 48 = 71.125; z = (27 - 22.5 - 0.5) / 8.43357 = 0.474295;
// p = 0.635289.
TEST(WilcoxonSignedRankTest, NormalApproximationWithZeroAndTies) {
  const std::vector<double> first = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> second = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const RankTestResult r = wilcoxonSignedRank(second, first);  // d = first - second
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.n, 9);
  EXPECT_DOUBLE_EQ(r.statistic, 27.0);
  EXPECT_NEAR(r.z, 0.4742953333830018, 1e-12);
  EXPECT_NEAR(r.p_value, 0.6352893188352069, 1e-12);
}

TEST(WilcoxonSignedRankTest, NoDifferenceGivesPOne) {
  const RankTestResult r = wilcoxonSignedRank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(r.n, 0);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
}

TEST(WilcoxonSignedRankTest, RefusesUnpairedSizes) {
  EXPECT_THROW(wilcoxonSignedRank({1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(wilcoxonSignedRank({}, {}), std::invalid_argument);
}

TEST(NormalUpperTailTest, KnownQuantiles) {
  EXPECT_NEAR(normalUpperTail(1.959963984540054), 0.025, 1e-15);
  EXPECT_DOUBLE_EQ(normalUpperTail(0.0), 0.5);
  EXPECT_NEAR(normalUpperTail(-1.0), 0.8413447460685429, 1e-15);
}

}  // namespace
}  // namespace uavsim::sim
