#include "sim/mission/world_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "planning/astar.h"
#include "planning/jump_point_search.h"
#include "planning/line_of_sight.h"
#include "sim/mission/mission_planner.h"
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

// The grid of every shipped scenario, computed by chunk where asked, against the whole grid
// built at once: the same blocked cells, every one, and the same distances (a seeded sample).
// Both with a rotated voxel object and a mesh, so that every kind of part is split by chunks.
void expectLazyEqualsWhole(const World& world, double resolution_m, double inflation_m,
                           const std::string& what) {
  const WorldGrid whole = buildWorldGrid(world, resolution_m, inflation_m);
  const LazyWorldGrid lazy = buildLazyWorldGrid(world, resolution_m, inflation_m);
  ASSERT_EQ(lazy.blocked.geometry(), whole.blocked.geometry()) << what;
  const planning::OccupancyGrid blocked = lazy.blocked.toOccupancyGrid();
  ASSERT_TRUE(
      std::equal(blocked.data().begin(), blocked.data().end(), whole.blocked.data().begin()))
      << what;
  ASSERT_EQ(lazy.distance.hasObstacles(), whole.distance.hasObstacles()) << what;
  std::mt19937 rng(5);
  const Eigen::Vector3i n = whole.blocked.size();
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3i c(std::uniform_int_distribution<>(0, n.x() - 1)(rng),
                            std::uniform_int_distribution<>(0, n.y() - 1)(rng),
                            std::uniform_int_distribution<>(0, n.z() - 1)(rng));
    ASSERT_EQ(lazy.distance.squaredDistance_cells(c), whole.distance.squaredDistance_cells(c))
        << what << " cell " << c.transpose();
    ASSERT_EQ(lazy.occupied->occupied(c), whole.occupied.occupied(c)) << what;
  }
}

// Calls f(name, scenario, the planner's prior world, resolution) for every shipped scenario, at
// its planner's resolution but the large sites' (1e8 cells at 1 m) at large_resolution_m: their
// objects are the same. Returns how many.
template <typename F>
int forEachShippedScenario(double large_resolution_m, const F& f) {
  int scenarios = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(UAVSIM_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string());
    const World prior = s.world.hasUnknownObjects() ? knownPart(s.world) : s.world;
    const double resolution = s.planner.resolution_m < 2.0 && prior.bounds.max_W.x() >= 1000
                                  ? large_resolution_m
                                  : s.planner.resolution_m;
    f(entry.path().filename().string(), s, prior, resolution);
    ++scenarios;
  }
  return scenarios;
}

TEST(WorldGrid, ComputedByChunkItIsTheWholeGridOfEveryShippedScenario) {
  const int scenarios = forEachShippedScenario(
      4.0, [](const std::string& name, const Scenario& s, const World& prior, double resolution) {
        expectLazyEqualsWhole(prior, resolution,
                              s.planner.safety_radius_m + s.vehicle.collision_radius_m, name);
      });
  EXPECT_GE(scenarios, 17);
}

// Jump point search on the grid computed by chunk against A* on the whole grid, from each
// shipped scenario's start to its planner's goal: the same status and the same cost.
TEST(WorldGrid, JumpPointSearchOnItHasAStarsCostInEveryShippedScenario) {
  int found = 0;
  // The large sites at 3 m: A*'s whole grid of 1e8 cells at 1 m takes seconds.
  forEachShippedScenario(3.0, [&](const std::string& name, const Scenario& s, const World& prior,
                                  double resolution) {
    const double inflation_m = s.planner.safety_radius_m + s.vehicle.collision_radius_m;
    const WorldGrid whole = buildWorldGrid(prior, resolution, inflation_m);
    const LazyWorldGrid lazy = buildLazyWorldGrid(prior, resolution, inflation_m);
    const planning::AStarResult a =
        planning::AStar(whole.blocked).planWorld(s.mission.start_W, missionGoal(s));
    const planning::AStarResult j =
        planning::JumpPointSearch(lazy.blocked).planWorld(s.mission.start_W, missionGoal(s));
    EXPECT_EQ(j.status, a.status) << name;
    if (!a.found() || !j.found()) return;
    EXPECT_NEAR(j.cost_m, a.cost_m, 1e-9 * a.cost_m) << name;
    EXPECT_NEAR(planning::pathLength_m(whole.blocked.geometry(), j.path), a.cost_m, 1e-9 * a.cost_m)
        << name;
    ++found;
  });
  EXPECT_GE(found, 12);
}

TEST(WorldGrid, ComputedByChunkItIsTheWholeGridWithRotatedVoxelsAndMeshes) {
  World w = emptyWorld();
  w.ground_height_m = 0.0;
  VoxelShape v;
  v.size_cells = {6, 5, 4};
  v.resolution_m = 0.8;
  v.origin_m = {1.0, 2.0, 0.5};
  for (int i = 0; i < 6; ++i) v.cells.push_back({i, i % 5, i % 4});
  WorldObject rotated{"voxels", ObjectClass::kGeneric, v, Eigen::Isometry3d::Identity()};
  rotated.X_WO.linear() =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 0.2, 1).normalized()).toRotationMatrix();
  rotated.X_WO.translation() = Eigen::Vector3d(7, 6, 3);
  w.objects.push_back(rotated);
  WorldObject aligned{"aligned", ObjectClass::kGeneric, v,
                      Eigen::Isometry3d(Eigen::Translation3d(2, 9, 4))};
  std::get<VoxelShape>(aligned.shape).resolution_m = 0.5;
  w.objects.push_back(aligned);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices_m = {{0, 0, 0}, {9, 1, 2}, {3, 8, 1}, {2, 2, 9}};
  mesh->triangles = {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 2, 3}};
  MeshShape m;
  m.mesh = mesh;
  w.objects.push_back(
      {"tetra", ObjectClass::kGeneric, m, Eigen::Isometry3d(Eigen::Translation3d(9, 3, 6))});
  w.objects.push_back({"pole", ObjectClass::kGeneric, CylinderShape{0.3, 12},
                       Eigen::Isometry3d(Eigen::Translation3d(15, 15, 6))});
  w.objects.push_back({"rock", ObjectClass::kGeneric, SphereShape{2.2},
                       Eigen::Isometry3d(Eigen::Translation3d(4, 15, 3))});
  for (double resolution : {0.5, 0.7, 1.0}) {
    ASSERT_NO_FATAL_FAILURE(
        expectLazyEqualsWhole(w, resolution, 0.9, "resolution " + std::to_string(resolution)));
  }
}

}  // namespace
}  // namespace uavsim::sim
