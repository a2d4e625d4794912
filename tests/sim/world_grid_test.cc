#include "sim/world_grid.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning/astar.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {
namespace {

World emptyWorld() {
  World w;
  w.name = "w";
  w.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(20, 20, 20)};
  return w;
}

TEST(WorldGrid, ThinConductorBlocksEveryCellItPassesThrough) {
  World w = emptyWorld();
  PowerLine line;
  line.name = "line";
  line.radius_m = 0.015;
  // A diagonal, sloping conductor: it crosses cells through faces, edges and near corners.
  const Eigen::Vector3d a(1.3, 2.7, 5.2), b(18.6, 15.1, 9.9);
  for (int k = 0; k < 40; ++k) {
    line.capsules.push_back({a + (b - a) * k / 40.0, a + (b - a) * (k + 1) / 40.0, 0.015});
  }
  w.power_lines.push_back(line);
  const planning::OccupancyGrid grid = voxelizeWorld(w, 1.0);
  // Every cell a dense sampling of the axis touches is occupied.
  for (int s = 0; s <= 20000; ++s) {
    const Eigen::Vector3d p = a + (b - a) * (s / 20000.0);
    const auto cell = grid.geometry().cellContaining(p);
    ASSERT_TRUE(cell.has_value());
    ASSERT_TRUE(grid.occupied(*cell)) << p.transpose();
  }
  // And not much else: a 1.5 cm wire touches few cells beyond those its axis crosses.
  EXPECT_LT(grid.occupiedCount(), 3 * 40);
}

TEST(WorldGrid, BoxesAndGroundInflateAsDocumented) {
  World w = emptyWorld();
  w.ground_height_m = 0.0;
  w.objects.push_back({"block", ObjectClass::kBuilding, BoxShape{{4, 4, 4}},
                       Eigen::Isometry3d(Eigen::Translation3d(10, 10, 10))});
  const WorldGrid g = buildWorldGrid(w, 1.0, 1.2);
  // The box covers cells 8..11 on each axis exactly.
  EXPECT_TRUE(g.occupied.occupied({8, 8, 8}));
  EXPECT_TRUE(g.occupied.occupied({11, 11, 11}));
  EXPECT_FALSE(g.occupied.occupied({12, 10, 10}));
  EXPECT_EQ(g.occupied.occupiedCount(), 4 * 4 * 4);
  // Inflation 1.2 + 0.5 = 1.7 cells, centre to centre: face neighbours (1) and edge
  // neighbours (1.41) are blocked, the cell two away across a face (2) is not.
  EXPECT_TRUE(g.blocked.occupied({12, 10, 10}));
  EXPECT_TRUE(g.blocked.occupied({12, 12, 10}));
  EXPECT_FALSE(g.blocked.occupied({12, 12, 12}));  // corner neighbour, sqrt 3 = 1.73
  EXPECT_FALSE(g.blocked.occupied({13, 10, 10}));
  EXPECT_DOUBLE_EQ(g.distance.distance_m({13, 10, 10}), 2.0);
  // Ground: centres below 1.2 m are blocked (z = 0.5), above are not (z = 1.5).
  EXPECT_TRUE(g.blocked.occupied({2, 2, 0}));
  EXPECT_FALSE(g.blocked.occupied({2, 2, 1}));
}

// A few objects: stamping the inflation around them is cheap, so the field is answered on
// demand, with every value and every blocked cell those of the dense transform. A world half
// full: the grid is transformed.
TEST(WorldGrid, TheFieldOfAFewObjectsIsAnsweredOnDemandWithTheDenseValues) {
  World w = emptyWorld();
  w.objects.push_back({"block", ObjectClass::kBuilding, BoxShape{{4, 4, 4}},
                       Eigen::Isometry3d(Eigen::Translation3d(10, 10, 10))});
  const WorldGrid sparse = buildWorldGrid(w, 1.0, 1.2);
  EXPECT_FALSE(sparse.distance.dense());
  const planning::DistanceField dense(sparse.occupied, planning::DistanceField::Storage::kDense);
  ASSERT_TRUE(dense.dense());
  const Eigen::Vector3i n = sparse.occupied.size();
  for (int z = 0; z < n.z(); ++z) {
    for (int y = 0; y < n.y(); ++y) {
      for (int x = 0; x < n.x(); ++x) {
        ASSERT_EQ(sparse.distance.squaredDistance_cells({x, y, z}),
                  dense.squaredDistance_cells({x, y, z}));
      }
    }
  }
  const planning::OccupancyGrid blocked = dense.inflate(1.2 + 0.5);
  ASSERT_TRUE(
      std::equal(blocked.data().begin(), blocked.data().end(), sparse.blocked.data().begin()));

  w.objects.push_back({"slab", ObjectClass::kBuilding, BoxShape{{20, 20, 10}},
                       Eigen::Isometry3d(Eigen::Translation3d(10, 10, 5))});
  EXPECT_TRUE(buildWorldGrid(w, 1.0, 1.2).distance.dense());
}

TEST(WorldGrid, MatchingVoxelObjectsMapCellForCell) {
  World w = emptyWorld();
  VoxelShape v;
  v.size_cells = {4, 4, 4};
  v.resolution_m = 0.5;
  v.origin_m = {1.0, 2.0, 0.5};
  v.cells = {{0, 0, 0}, {3, 3, 3}, {1, 2, 0}};
  WorldObject o{"field", ObjectClass::kGeneric, v,
                Eigen::Isometry3d(Eigen::Translation3d(2, 0, 0))};
  w.objects.push_back(o);
  const planning::OccupancyGrid grid = voxelizeWorld(w, 0.5);
  EXPECT_EQ(grid.occupiedCount(), 3);
  // Cell (0,0,0) of the file spans origin + pose = (3, 2, 0.5): grid cell (6, 4, 1).
  EXPECT_TRUE(grid.occupied({6, 4, 1}));
  EXPECT_TRUE(grid.occupied({9, 7, 4}));
  EXPECT_TRUE(grid.occupied({7, 6, 1}));
  // On another lattice the cells are boxes, each covering every grid cell it meets.
  const planning::OccupancyGrid coarse = voxelizeWorld(w, 1.0);
  EXPECT_TRUE(coarse.occupied({3, 2, 0}));
  EXPECT_GE(coarse.occupiedCount(), 3);
}

}  // namespace
}  // namespace uavsim::sim
