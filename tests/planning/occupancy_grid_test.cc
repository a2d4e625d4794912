#include "planning/occupancy_grid.h"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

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

int64_t bruteCount(const OccupancyGrid& grid) {
  const auto d = grid.data();
  return std::count(d.begin(), d.end(), uint8_t{1});
}

std::vector<int64_t> listed(const OccupancyGrid& grid) {
  std::vector<int64_t> out;
  grid.forEachOccupied([&](int64_t i) { out.push_back(i); });
  return out;
}

std::vector<int64_t> bruteList(const OccupancyGrid& grid) {
  std::vector<int64_t> out;
  for (int64_t i = 0; i < grid.cellCount(); ++i) {
    if (grid.occupiedAt(i)) out.push_back(i);
  }
  return out;
}

TEST(OccupancyGridTest, CountAndListingFollowEveryWrite) {
  // Spans several 4096-cell pages, with a partial last page.
  OccupancyGrid grid(GridGeometry({0, 0, 0}, 1.0, {37, 29, 23}));
  std::mt19937 rng(3);
  std::uniform_int_distribution<int64_t> cell(0, grid.cellCount() - 1);
  std::bernoulli_distribution set(0.7);
  for (int n = 0; n < 3000; ++n) grid.setOccupiedAt(cell(rng), set(rng));
  EXPECT_EQ(grid.occupiedCount(), bruteCount(grid));
  EXPECT_EQ(listed(grid), bruteList(grid));
  // A range over cells partly set already counts each cell once.
  grid.setRangeOccupied(5000, 9000);
  grid.setRangeOccupied(8000, 8000);
  EXPECT_EQ(grid.occupiedCount(), bruteCount(grid));
  EXPECT_EQ(listed(grid), bruteList(grid));
  EXPECT_THROW(grid.setRangeOccupied(10, grid.cellCount() + 1), std::invalid_argument);
  grid.clear();
  EXPECT_EQ(grid.occupiedCount(), 0);
  EXPECT_EQ(bruteCount(grid), 0);
  EXPECT_TRUE(listed(grid).empty());
}

TEST(OccupancyGridTest, CopiesAreIndependent) {
  OccupancyGrid a(GridGeometry({0, 0, 0}, 1.0, {50, 40, 30}));
  a.setOccupied({1, 2, 3});
  a.setOccupied({49, 39, 29});
  OccupancyGrid b = a;  // shares a's storage until one of them is written
  EXPECT_EQ(b.data().data(), a.data().data());
  b.setOccupied({10, 10, 10});
  b.setOccupied({1, 2, 3}, false);
  EXPECT_NE(b.data().data(), a.data().data());
  EXPECT_TRUE(a.occupied({1, 2, 3}));
  EXPECT_FALSE(a.occupied({10, 10, 10}));
  EXPECT_EQ(a.occupiedCount(), 2);
  EXPECT_EQ(b.occupiedCount(), 2);
  EXPECT_EQ(bruteCount(a), 2);
  EXPECT_EQ(bruteCount(b), 2);
  EXPECT_EQ(listed(b), bruteList(b));
  OccupancyGrid c = a;
  c.clear();  // clearing a shared grid leaves the other as it was
  EXPECT_EQ(a.occupiedCount(), 2);
  EXPECT_TRUE(a.occupied({49, 39, 29}));
  EXPECT_EQ(c.occupiedCount(), 0);
  EXPECT_EQ(bruteCount(c), 0);
  c = b;
  EXPECT_EQ(listed(c), bruteList(b));
  // A moved-from grid takes a new value.
  OccupancyGrid d = std::move(c);
  EXPECT_EQ(listed(d), bruteList(b));
  c = a;
  EXPECT_EQ(c.occupiedCount(), 2);
  EXPECT_TRUE(c.occupied({49, 39, 29}));
}

}  // namespace
}  // namespace uavsim::planning
