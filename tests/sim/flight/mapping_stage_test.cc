#include "sim/flight/mapping_stage.h"

#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "control/cascade_gains.h"
#include "sim/flight/flight.h"
#include "sim/mission/world_grid.h"
#include "sim/physics/physics_world.h"

namespace uavsim::sim {
namespace {

// A 30 x 20 x 8 m world at 0.5 m cells with one unknown box beside a straight path along x at
// y = 0, z = 2: its near face at y = 5.2 (inside a cell, off the cell faces), spanning x
// 8.1-12.1 and z 0.9-2.9, all within the lidar's +-15 deg rings from the path.
Scenario boxBesidePath() {
  Scenario s;
  s.name = "mapping";
  s.world.bounds = {Eigen::Vector3d(0, -10, 0), Eigen::Vector3d(30, 10, 8)};
  WorldObject box;
  box.name = "box";
  box.shape = BoxShape{{4.0, 2.0, 2.0}};
  box.X_WO.translation() = Eigen::Vector3d(10.1, 6.2, 1.9);
  box.known = false;
  s.world.objects.push_back(box);
  s.planner.resolution_m = 0.5;
  RangeSensorParams lidar = rangeSensorDefaults(RangeSensorType::kLidar);
  lidar.sigma_m = 0.0;
  lidar.max_range_m = 15.0;
  s.disturbances.sensors.range = lidar;
  s.controller.gains = control::cascadePreset();
  return s;
}

// Sweeps the path at 5 scans per metre; the estimate is the truth moved by `offset_W`.
void sweep(const Scenario& s, MappingStage& stage, const Eigen::Vector3d& offset_W) {
  const FlightModel model(s);
  FlightData d;
  for (int k = 0; k <= 75; ++k) {
    d.t_s = 0.1 * k;
    d.x.p_W = Eigen::Vector3d(5.0 + 0.2 * k, 0.0, 2.0);
    d.estimate.p_W = d.x.p_W + offset_W;
    stage.sense(model, d);
  }
}

std::set<std::tuple<int, int, int>> occupiedCells(const planning::OccupancyGrid& g) {
  std::set<std::tuple<int, int, int>> cells;
  for (std::int64_t i = 0; i < g.cellCount(); ++i) {
    if (!g.occupiedAt(i)) continue;
    const Eigen::Vector3i c = g.geometry().cellFromFlat(i);
    cells.insert({c.x(), c.y(), c.z()});
  }
  return cells;
}

TEST(MappingStage, ASweepMapsTheFaceItSeesAndNothingFartherThanACellFromTheWorld) {
  const Scenario s = boxBesidePath();
  const FlightModel model(s);
  MappingStage stage(model);
  EXPECT_EQ(stage.map().occupancy().occupiedCount(), 0);  // the box is not in the prior
  sweep(s, stage, Eigen::Vector3d::Zero());
  const planning::OccupancyGrid& map = stage.map().occupancy();
  const planning::OccupancyGrid truth = voxelizeWorld(s.world, 0.5);
  ASSERT_EQ(map.geometry(), truth.geometry());
  // The near face, y 5.2 (row j 30 of the grid from y = -10): its cells x 8.5-12 (i 17-23) and
  // z 1-2.5 (k 2-5), which it covers fully (the slivers at its edges may fall between rings).
  for (int i = 17; i <= 23; ++i) {
    for (int k = 2; k <= 5; ++k) {
      EXPECT_TRUE(truth.occupied({i, 30, k}));
      EXPECT_TRUE(map.occupied({i, 30, k})) << i << " " << k;
    }
  }
  const MappingSummary m = stage.summary();
  EXPECT_EQ(m.false_occupied_beyond_one_cell, 0);
  EXPECT_EQ(m.false_occupied_cells, 0);  // no noise, no estimate error, faces inside cells
  EXPECT_GT(m.occupied_cells, 40);
  EXPECT_GE(m.revision, static_cast<std::uint64_t>(m.occupied_cells));
  ASSERT_EQ(m.unknown_objects.size(), 1u);
  ASSERT_TRUE(m.unknown_objects[0].time_s);
  EXPECT_EQ(*m.unknown_objects[0].time_s, 0.0);  // in view from the first scan
  EXPECT_EQ(m.scans, 76);
}

TEST(MappingStage, AnEstimateOffsetShiftsTheMapByThatOffset) {
  const Scenario s = boxBesidePath();
  const FlightModel model(s);
  MappingStage exact(model);
  MappingStage shifted(model);
  sweep(s, exact, Eigen::Vector3d::Zero());
  sweep(s, shifted, Eigen::Vector3d(1.0, 0.0, 0.0));  // two cells along x
  const auto a = occupiedCells(exact.map().occupancy());
  const auto b = occupiedCells(shifted.map().occupancy());
  ASSERT_FALSE(a.empty());
  std::set<std::tuple<int, int, int>> moved;
  for (const auto& [i, j, k] : a) moved.insert({i + 2, j, k});
  EXPECT_EQ(b, moved);
  EXPECT_GT(shifted.summary().false_occupied_cells, 0);
}

Scenario flightPastABox(bool with_sensor) {
  Scenario s;
  s.name = "test";
  s.world.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(40, 20, 10)};
  s.world.ground_height_m = 0.0;
  WorldObject box;
  box.name = "wall";
  box.shape = BoxShape{{2.0, 2.0, 6.0}};
  box.X_WO.translation() = Eigen::Vector3d(20.3, 14.3, 3.0);  // faces inside cells
  box.known = false;
  s.world.objects.push_back(box);
  s.mission.start_W = {5.0, 10.0, 3.0};
  s.mission.goal_W = {35.0, 10.0, 3.0};
  s.controller.gains = control::cascadePreset();
  s.controller.estimator = Estimator::kEkf;
  s.sim.max_time_s = 40.0;
  if (with_sensor) {
    RangeSensorParams lidar = rangeSensorDefaults(RangeSensorType::kLidar);
    lidar.dropout = 0.1;
    s.disturbances.sensors.range = lidar;
  }
  return s;
}

TEST(MappingStage, TheSensorAndMapChangeNothingOfTheFlight) {
  const FlightResult without = fly(flightPastABox(false));
  const FlightResult with = fly(flightPastABox(true));
  ASSERT_TRUE(without.success) << without.failure_detail;
  EXPECT_FALSE(without.mapping);
  ASSERT_TRUE(with.mapping);
  ASSERT_EQ(with.log.size(), without.log.size());
  for (std::size_t i = 0; i < with.log.size(); ++i) {
    ASSERT_EQ(with.log[i].p_W, without.log[i].p_W) << "row " << i;
  }
  const MappingSummary& m = *with.mapping;
  ASSERT_EQ(m.unknown_objects.size(), 1u);
  ASSERT_TRUE(m.unknown_objects[0].time_s);
  EXPECT_LT(*m.unknown_objects[0].range_m, 100.0);
  ASSERT_TRUE(m.unknown_held_fraction);
  EXPECT_GT(*m.unknown_held_fraction, 0.3);
  ASSERT_TRUE(m.false_occupied_fraction);
  EXPECT_LT(*m.false_occupied_fraction, 0.2);
  EXPECT_EQ(m.false_occupied_beyond_one_cell, 0);
}

}  // namespace
}  // namespace uavsim::sim
