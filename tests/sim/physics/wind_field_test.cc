#include "sim/physics/wind_field.h"

#include <gtest/gtest.h>

#include <cmath>

namespace uavsim::sim {
namespace {

TEST(WindField, PowerLawShearFromTheReferenceHeight) {
  WindParams p;
  p.mean_mps = {4, 3, 0};
  p.reference_height_m = 10.0;
  p.shear_exponent = 1.0 / 7.0;
  const WindField wind(p, 2.0, 0.001, 1);  // ground at z = 2
  EXPECT_NEAR((wind.steady_W(0, {0, 0, 12}) - p.mean_mps).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wind.steady_W(0, {0, 0, 42}).norm(), 5.0 * std::pow(4.0, 1.0 / 7.0), 1e-12);
  EXPECT_NEAR(wind.steady_W(0, {0, 0, 3}).norm(), 5.0 * std::pow(0.1, 1.0 / 7.0), 1e-12);
  p.shear_exponent = 0.0;
  EXPECT_EQ(WindField(p, 2.0, 0.001, 1).steady_W(0, {0, 0, 3}), p.mean_mps);
}

TEST(WindField, OneMinusCosineGustIsExact) {
  WindParams p;
  p.shear_exponent = 0.0;
  p.gusts = {{2.0, 4.0, {0, 6, -2}}};
  const WindField wind(p, std::nullopt, 0.001, 1);
  for (double t = 0; t < 8; t += 0.37) {
    const double tau = t - 2.0;
    const double f = (tau < 0 || tau > 4) ? 0.0 : 0.5 * (1 - std::cos(2 * M_PI * tau / 4));
    EXPECT_NEAR((wind.steady_W(t, {0, 0, 5}) - f * Eigen::Vector3d(0, 6, -2)).norm(), 0.0, 1e-12);
  }
  // Peak at mid-gust.
  EXPECT_NEAR(wind.steady_W(4.0, {0, 0, 5}).y(), 6.0, 1e-12);
}

TEST(WindField, TurbulenceIsInWindAxesAndSeeded) {
  WindParams p;
  p.mean_mps = {0, 5, 0};  // from the south: u is +y, v is -x
  p.shear_exponent = 0.0;
  p.turbulence = Turbulence::kExplicit;
  p.turbulence_sigma_mps = {2.0, 1e-6, 1e-6};  // only u
  p.turbulence_length_m = {50, 50, 50};
  WindField a(p, 0.0, 0.01, 3), b(p, 0.0, 0.01, 3);
  double sum_sq_x = 0, sum_sq_y = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d va = a.advance(i * 0.01, {0, 0, 10});
    ASSERT_EQ(va, b.advance(i * 0.01, {0, 0, 10}));
    sum_sq_x += va.x() * va.x();
    sum_sq_y += (va.y() - 5) * (va.y() - 5);
  }
  EXPECT_LT(sum_sq_x, 1e-6 * sum_sq_y);
  EXPECT_GT(sum_sq_y / 20000, 0.5);
}

}  // namespace
}  // namespace uavsim::sim
