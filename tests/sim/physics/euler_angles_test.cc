#include "sim/physics/euler_angles.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace uavsim::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// wrapAngle returns what std::remainder(a, 2 pi) returns, bit for bit: inside [-pi, pi] (where it
// skips the division), at both ends, just past them and far out.
TEST(EulerAnglesTest, WrapAngleIsTheRemainderBitForBit) {
  const double inf = std::numeric_limits<double>::infinity();
  for (double a : {0.0, -0.0, 1e-300, -0.7, 2.5, kPi, -kPi, std::nextafter(kPi, inf),
                   std::nextafter(-kPi, -inf), std::nextafter(kPi, 0.0), 1.5 * kPi, -1.5 * kPi,
                   3.0 * kPi, -3.0 * kPi, 7.0, -7.0, 1e6, -1e17}) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(wrapAngle(a)),
              std::bit_cast<std::uint64_t>(std::remainder(a, 2.0 * kPi)))
        << "angle " << a;
    EXPECT_LE(std::abs(wrapAngle(a)), kPi) << "angle " << a;
  }
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
}

}  // namespace
}  // namespace uavsim::sim
