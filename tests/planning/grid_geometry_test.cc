#include "planning/grid_geometry.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

TEST(GridGeometryTest, FromBoundsTakesTheCeilingOfTheExtent) {
  const auto g = GridGeometry::fromBounds({0, 0, 0}, {100, 100, 100}, 1.0);
  EXPECT_EQ(g.size(), Eigen::Vector3i(100, 100, 100));
  // 100 / 0.1 is 1000.0000000000001 in floating point: still 1000 cells.
  EXPECT_EQ(GridGeometry::fromBounds({0, 0, 0}, {100, 10, 1}, 0.1).size(),
            Eigen::Vector3i(1000, 100, 10));
  const auto h = GridGeometry::fromBounds({-1, 2, 0}, {9.5, 3, 0.2}, 1.0);
  EXPECT_EQ(h.size(), Eigen::Vector3i(11, 1, 1));
  EXPECT_EQ(h.origin_W(), Eigen::Vector3d(-1, 2, 0));
  // The grid covers the bounds, perhaps a little more.
  EXPECT_DOUBLE_EQ(h.max_W().x(), 10.0);
  EXPECT_EQ(h.cellCount(), 11);
}

TEST(GridGeometryTest, RejectsInvalidInput) {
  EXPECT_THROW(GridGeometry({0, 0, 0}, 0.0, {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(GridGeometry({0, 0, 0}, -1.0, {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(GridGeometry({0, 0, 0}, std::numeric_limits<double>::quiet_NaN(), {1, 1, 1}),
               std::invalid_argument);
  EXPECT_THROW(GridGeometry({0, 0, 0}, 1.0, {0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(GridGeometry({0, std::numeric_limits<double>::infinity(), 0}, 1.0, {1, 1, 1}),
               std::invalid_argument);
  EXPECT_THROW(GridGeometry({0, 0, 0}, 1.0, {2000, 2000, 2000}), std::invalid_argument);
  EXPECT_THROW(GridGeometry::fromBounds({0, 0, 0}, {10, 0, 10}, 1.0), std::invalid_argument);
  EXPECT_THROW(GridGeometry::fromBounds({0, 0, 0}, {10, 10, 10}, 0.0), std::invalid_argument);
  try {
    GridGeometry({0, 0, 0}, 0.0, {1, 1, 1});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("resolution"), std::string::npos) << e.what();
  }
}

TEST(GridGeometryTest, CellCentresBoxesAndConversions) {
  const GridGeometry g({10, -5, 2}, 0.5, {4, 6, 8});
  EXPECT_TRUE(g.cellCenter_W({0, 0, 0}).isApprox(Eigen::Vector3d(10.25, -4.75, 2.25)));
  EXPECT_TRUE(g.cellCenter_W({3, 5, 7}).isApprox(Eigen::Vector3d(11.75, -2.25, 5.75)));
  const Eigen::AlignedBox3d box = g.cellBox_W({1, 2, 3});
  EXPECT_TRUE(box.min().isApprox(Eigen::Vector3d(10.5, -4.0, 3.5)));
  EXPECT_TRUE(box.max().isApprox(Eigen::Vector3d(11.0, -3.5, 4.0)));
  // A cell's span is half-open for cellOf.
  EXPECT_EQ(g.cellOf({10.5, -4.0, 3.5}), Eigen::Vector3i(1, 2, 3));
  EXPECT_EQ(g.cellOf({10.49, -4.01, 3.49}), Eigen::Vector3i(0, 1, 2));
  // Outside, each index is clamped to -1 or size so it stays representable.
  EXPECT_EQ(g.cellOf({9.9, 0, 0}), Eigen::Vector3i(-1, 6, -1));
  EXPECT_FALSE(g.contains(g.cellOf({9.9, 0, 0})));
  // Far away points stay representable.
  EXPECT_FALSE(g.contains(g.cellOf({1e300, -1e300, 0})));
  EXPECT_EQ(g.cellOf({std::numeric_limits<double>::quiet_NaN(), 10.1, 2.1}),
            Eigen::Vector3i(-1, 6, 0));
  for (int k = 0; k < 8; ++k) {
    for (int j = 0; j < 6; ++j) {
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3i c(i, j, k);
        EXPECT_EQ(g.cellOf(g.cellCenter_W(c)), c);
        EXPECT_EQ(g.cellFromFlat(g.flatIndex(c)), c);
        EXPECT_EQ(g.flatIndex(c), i + 4 * (j + 6 * k));
      }
    }
  }
}

TEST(GridGeometryTest, CellContainingUsesClosedBounds) {
  const GridGeometry g({0, 0, 0}, 1.0, {100, 100, 100});
  // The study's goal (100, 100, 10) lies on the far face of a [0, 100]^3 volume.
  EXPECT_EQ(g.cellContaining({100, 100, 10}), Eigen::Vector3i(99, 99, 10));
  EXPECT_EQ(g.cellContaining({0, 0, 10}), Eigen::Vector3i(0, 0, 10));
  EXPECT_FALSE(g.cellContaining({100.001, 50, 50}).has_value());
  EXPECT_FALSE(g.cellContaining({50, -0.001, 50}).has_value());
  EXPECT_FALSE(g.cellContaining({50, std::numeric_limits<double>::quiet_NaN(), 50}).has_value());
}

TEST(GridGeometryTest, CellRangeCoversTheCellsTouchingABox) {
  const GridGeometry g({0, 0, 0}, 1.0, {10, 10, 10});
  auto r = g.cellRange({Eigen::Vector3d(2.5, 3.0, 0.2), Eigen::Vector3d(4.0, 3.5, 0.3)});
  ASSERT_TRUE(r.has_value());
  // x: 2.5 .. 4.0 touches cells 2, 3 and (at its face) 4; y = 3.0 touches cell 2 at its face.
  EXPECT_EQ(r->first, Eigen::Vector3i(2, 2, 0));
  EXPECT_EQ(r->second, Eigen::Vector3i(4, 3, 0));
  // Clipped to the grid; none when entirely outside.
  r = g.cellRange({Eigen::Vector3d(-5, -5, -5), Eigen::Vector3d(0.5, 20, 0.5)});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, Eigen::Vector3i(0, 0, 0));
  EXPECT_EQ(r->second, Eigen::Vector3i(0, 9, 0));
  EXPECT_FALSE(g.cellRange({Eigen::Vector3d(11, 0, 0), Eigen::Vector3d(12, 1, 1)}).has_value());
}

}  // namespace
}  // namespace uavsim::planning
