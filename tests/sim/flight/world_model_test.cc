// What one flight builds of its world: one clearance geometry and one voxelisation per world (the
// world, and the known part the planner and the map's prior see), whatever stages read them.
#include "sim/mission/world_model.h"

#include <gtest/gtest.h>

#include <string>

#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/mission_planner.h"
#include "sim/mission/world_grid.h"

namespace uavsim::sim {
namespace {

struct Built {
  std::int64_t geometries = ClearanceMonitor::Geometry::built();
  std::int64_t voxelizations = worldVoxelizations();
  std::int64_t newGeometries() const { return ClearanceMonitor::Geometry::built() - geometries; }
  std::int64_t newVoxelizations() const { return worldVoxelizations() - voxelizations; }
};

// replan_forest: objects the planner does not know, a range sensor mapping them, re-planning on
// the map; flown for its first seconds (every stage is built and runs).
class OneFlightTest : public ::testing::TestWithParam<const char*> {};

TEST_P(OneFlightTest, BuildsOneGeometryAndOneVoxelisationOfTheWorldAndOfItsKnownPart) {
  const Built before;
  const CompiledMission m =
      compileMission(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/replan_forest.yaml",
                     {{"planner.search", GetParam()}, {"sim.max_time", "4"}});
  ASSERT_TRUE(m.scenario.world.hasUnknownObjects());
  ASSERT_TRUE(m.scenario.disturbances.sensors.range && m.scenario.replanning.enabled);
  const FlightResult r = fly(m.scenario, m.world);
  ASSERT_GT(r.sim_time_s, 3.9);
  ASSERT_TRUE(r.mapping);
  // The world (the flight's clearance, the map's truth) and its known part (the plan's check,
  // the plan's grid, the map's prior, re-planning's prior): two of each, no more.
  EXPECT_EQ(before.newGeometries(), 2);
  EXPECT_EQ(before.newVoxelizations(), 2);
  // Flying it again in the same model builds nothing.
  const Built again;
  const FlightResult r2 = fly(m.scenario, m.world);
  EXPECT_EQ(again.newGeometries(), 0);
  EXPECT_EQ(again.newVoxelizations(), 0);
  EXPECT_EQ(r2.log.size(), r.log.size());
  EXPECT_EQ(r2.log.back().p_W, r.log.back().p_W);
}

INSTANTIATE_TEST_SUITE_P(GridSearches, OneFlightTest, ::testing::Values("jps", "astar"));

TEST(WorldModelTest, AWorldWithEveryObjectKnownIsItsOwnKnownPart) {
  World w;
  w.bounds = {Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 10, 10)};
  w.objects.push_back({});
  w.objects.back().name = "box";
  w.objects.back().shape = BoxShape{Eigen::Vector3d(1, 1, 1)};
  w.objects.back().X_WO.translation() = Eigen::Vector3d(5.2, 5.2, 5.2);
  const Built before;
  const WorldModel model(w);
  EXPECT_EQ(&model.known(), &model.world());
  EXPECT_EQ(&model.knownClearance(), &model.clearance());
  EXPECT_EQ(&model.knownOccupancy(0.5), &model.occupancy(0.5));
  EXPECT_NE(&model.occupancy(0.25), &model.occupancy(0.5));
  // The 1 m box from 4.7 m to 5.7 m on each axis meets 3 cells of 0.5 m and 5 of 0.25 m along
  // each; each resolution voxelised once.
  EXPECT_EQ(model.occupancy(0.5).occupiedCount(), 27);
  EXPECT_EQ(model.occupancy(0.25).occupiedCount(), 125);
  EXPECT_EQ(before.newGeometries(), 1);
  EXPECT_EQ(before.newVoxelizations(), 2);
}

}  // namespace
}  // namespace uavsim::sim
