#include "sim/scenario/catenary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace uavsim::sim {
namespace {

TEST(Catenary, LevelSpanHasTheClosedFormShape) {
  // Level span of 50 m: z(u) = z0 + c (cosh((u - 25)/c) - cosh(25/c)), sag = c (cosh(25/c) - 1).
  const Catenary cat({25, 50, 10}, {75, 50, 10}, 1.0);
  const double c = cat.parameter_m();
  EXPECT_NEAR(c * (std::cosh(25.0 / c) - 1.0), 1.0, 1e-9);
  EXPECT_NEAR(cat.midSpanSag_m(), 1.0, 1e-9);
  for (double s : {0.1, 0.3, 0.5, 0.8}) {
    const double u = 50.0 * s;
    const Eigen::Vector3d p = cat.point(s);
    EXPECT_NEAR(p.z(), 10.0 + c * (std::cosh((u - 25.0) / c) - std::cosh(25.0 / c)), 1e-9);
    EXPECT_NEAR(p.x(), 25.0 + u, 1e-12);
    EXPECT_DOUBLE_EQ(p.y(), 50.0);
  }
  // Symmetric and lowest at mid-span.
  EXPECT_NEAR(cat.point(0.2).z(), cat.point(0.8).z(), 1e-9);
  EXPECT_LT(cat.point(0.5).z(), cat.point(0.45).z());
}

TEST(Catenary, UnequalHeightsKeepAttachmentsAndSag) {
  const Eigen::Vector3d a(0, 0, 20), b(30, 40, 12);  // 50 m horizontal, 8 m lower
  const Catenary cat(a, b, 2.5);
  EXPECT_EQ(cat.point(0.0), a);
  EXPECT_EQ(cat.point(1.0), b);
  EXPECT_NEAR(cat.midSpanSag_m(), 2.5, 1e-9);
  const auto pts = cat.polyline(1.0);
  EXPECT_EQ(pts.front(), a);
  EXPECT_EQ(pts.back(), b);
  // Chords at most 1 m, and the polyline's ends are the attachment points exactly.
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_LE((pts[i] - pts[i - 1]).norm(), 1.0);
  // Catenary ODE: z'' = sqrt(1 + z'^2) / c, checked by finite differences.
  const double c = cat.parameter_m(), L = 50.0, h = 1e-3;
  for (double s : {0.2, 0.5, 0.7}) {
    const double z0 = cat.point(s - h / L).z(), z1 = cat.point(s).z(),
                 z2 = cat.point(s + h / L).z();
    const double d1 = (z2 - z0) / (2 * h), d2 = (z2 - 2 * z1 + z0) / (h * h);
    EXPECT_NEAR(d2, std::sqrt(1 + d1 * d1) / c, 1e-4);
  }
}

TEST(Catenary, ZeroSagIsTheChord) {
  const Catenary cat({0, 0, 10}, {10, 0, 14}, 0.0);
  EXPECT_TRUE(std::isinf(cat.parameter_m()));
  EXPECT_NEAR((cat.point(0.25) - Eigen::Vector3d(2.5, 0, 11)).norm(), 0.0, 1e-12);
  EXPECT_EQ(cat.polyline(1.0).size(), 12u);  // 10.77 m in chords of at most 1 m
}

TEST(Catenary, Rejects) {
  EXPECT_THROW(Catenary({0, 0, 0}, {0, 0, 10}, 1.0), std::invalid_argument);
  EXPECT_THROW(Catenary({0, 0, 0}, {10, 0, 0}, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::sim
