#include "planning/inflated_map.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "planning/distance_field.h"

namespace uavsim::planning {
namespace {

OccupancyGrid randomCells(const GridGeometry& g, int count, std::mt19937& rng) {
  OccupancyGrid grid(g);
  std::uniform_int_distribution<std::int64_t> cell(0, g.cellCount() - 1);
  for (int i = 0; i < count; ++i) grid.setOccupiedAt(cell(rng));
  return grid;
}

// Cell for cell the grid a fresh DistanceField inflation gives, with the extra cells.
void expectSameAsFresh(const InflatedMap& map, const OccupancyGrid& occupancy, double radius_m,
                       const OccupancyGrid& extra) {
  const OccupancyGrid fresh = DistanceField(occupancy).inflate(radius_m);
  for (std::int64_t i = 0; i < occupancy.cellCount(); ++i) {
    ASSERT_EQ(map.blocked().occupiedAt(i), fresh.occupiedAt(i) || extra.occupiedAt(i))
        << "cell " << i;
  }
}

TEST(InflatedMap, AddedCellsGiveTheSameBlockedGridAsAFreshInflation) {
  const GridGeometry g({0, 0, 0}, 0.5, {30, 24, 12});
  std::mt19937 rng(7);
  OccupancyGrid extra(g);
  for (int i = 0; i < 30; ++i) extra.setOccupied({i, 0, 0});
  for (const double radius : {0.0, 0.5, 0.75, 1.25, 1.75}) {
    OccupancyGrid occupancy = randomCells(g, 20, rng);
    InflatedMap map(occupancy, radius, extra);
    EXPECT_EQ(map.rebuilds(), 1);
    expectSameAsFresh(map, occupancy, radius, extra);
    for (int step = 0; step < 5; ++step) {
      const OccupancyGrid more = randomCells(g, 15, rng);
      for (std::int64_t i = 0; i < g.cellCount(); ++i) {
        if (more.occupiedAt(i)) occupancy.setOccupiedAt(i);
      }
      EXPECT_FALSE(map.update(occupancy).empty());
      expectSameAsFresh(map, occupancy, radius, extra);
    }
    EXPECT_EQ(map.rebuilds(), 1) << "additions only stamp";
  }
}

TEST(InflatedMap, AFreedCellUnblocksItsSurroundingsWithoutARebuild) {
  const GridGeometry g({0, 0, 0}, 1.0, {20, 20, 5});
  OccupancyGrid occupancy(g);
  occupancy.setOccupied({10, 10, 2});
  occupancy.setOccupied({13, 10, 2});
  InflatedMap map(occupancy, 2.5, OccupancyGrid(g));
  EXPECT_TRUE(map.blocked().occupied({8, 10, 2}));
  EXPECT_TRUE(map.blocked().occupied({12, 10, 2}));
  occupancy.setOccupied({10, 10, 2}, false);
  EXPECT_TRUE(map.update(occupancy).empty());
  EXPECT_EQ(map.rebuilds(), 1);
  EXPECT_FALSE(map.blocked().occupied({8, 10, 2}));
  EXPECT_TRUE(map.blocked().occupied({12, 10, 2}));  // within 2.5 m of the other cell
  expectSameAsFresh(map, occupancy, 2.5, OccupancyGrid(g));
  EXPECT_TRUE(map.update(occupancy).empty());  // nothing changed: nothing done
  EXPECT_EQ(map.rebuilds(), 1);
}

// Cells sensed and lost again, as a noisy map's come and go: after every update the same cells
// as a fresh inflation; an update that frees half the grid's cells rebuilds it instead.
TEST(InflatedMap, CellsComingAndGoingGiveTheSameBlockedGridAsAFreshInflation) {
  const GridGeometry g({0, 0, 0}, 0.5, {60, 48, 24});
  std::mt19937 rng(11);
  OccupancyGrid extra(g);
  for (int i = 0; i < 48; ++i) extra.setOccupied({0, i, 3});
  for (const double radius : {0.5, 1.25, 1.75}) {
    OccupancyGrid occupancy = randomCells(g, 60, rng);
    InflatedMap map(occupancy, radius, extra);
    std::uniform_int_distribution<std::int64_t> cell(0, g.cellCount() - 1);
    for (int step = 0; step < 20; ++step) {
      for (int k = 0; k < 6; ++k) occupancy.setOccupiedAt(cell(rng), k % 2 == 0);
      // Free some of the occupied ones outright.
      std::vector<std::int64_t> occupied;
      occupancy.forEachOccupied([&](std::int64_t i) { occupied.push_back(i); });
      for (std::size_t k = step % 4; k < occupied.size(); k += 17) {
        occupancy.setOccupiedAt(occupied[k], false);
      }
      map.update(occupancy);
      expectSameAsFresh(map, occupancy, radius, extra);
    }
    EXPECT_EQ(map.rebuilds(), 1) << radius;
    // Half the grid occupied, then all of it freed at once.
    const OccupancyGrid dense = randomCells(g, static_cast<int>(g.cellCount() * 7 / 10), rng);
    map.update(dense);
    expectSameAsFresh(map, dense, radius, extra);
    EXPECT_EQ(map.rebuilds(), 1) << radius;
    const OccupancyGrid empty(g);
    map.update(empty);
    expectSameAsFresh(map, empty, radius, extra);
    // Recomputed, unless the ball is the cell itself (0.5 m at 0.5 m: a lookup a freed cell).
    EXPECT_EQ(map.rebuilds(), radius > 0.5 ? 2 : 1) << "freeing half the grid recomputes it";
  }
}

}  // namespace
}  // namespace uavsim::planning
