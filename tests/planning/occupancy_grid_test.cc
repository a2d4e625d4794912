#include "planning/occupancy_grid.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace uavsim::planning {
namespace {

TEST(OccupancyGridTest, StartsFreeAndMarksCells) {
  OccupancyGrid grid = OccupancyGrid::fromBounds({0, 0, 0}, {4, 3, 2}, 0.5);
  EXPECT_EQ(grid.size(), Eigen::Vector3i(8, 6, 4));
  EXPECT_EQ(grid.cellCount(), 192);
  EXPECT_EQ(grid.occupiedCount(), 0);
  grid.setOccupied({7, 5, 3});
  grid.setOccupied({0, 0, 0});
  grid.setOccupied({0, 0, 0});
  EXPECT_EQ(grid.occupiedCount(), 2);
  EXPECT_TRUE(grid.occupied({7, 5, 3}));
  EXPECT_FALSE(grid.occupied({6, 5, 3}));
  EXPECT_EQ(grid.data()[grid.geometry().flatIndex({7, 5, 3})], 1);
  grid.setOccupied({7, 5, 3}, false);
  EXPECT_EQ(grid.occupiedCount(), 1);
  grid.clear();
  EXPECT_EQ(grid.occupiedCount(), 0);
}

TEST(OccupancyGridTest, OutsideIsBlockedAndCannotBeSet) {
  OccupancyGrid grid(GridGeometry({0, 0, 0}, 1.0, {2, 2, 2}));
  EXPECT_FALSE(grid.isBlocked({1, 1, 1}));
  EXPECT_TRUE(grid.isBlocked({2, 1, 1}));
  EXPECT_TRUE(grid.isBlocked({0, -1, 0}));
  EXPECT_THROW(grid.setOccupied({0, 0, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace uavsim::planning
