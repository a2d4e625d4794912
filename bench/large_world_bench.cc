// The planner's set-up against the world's volume: a 1 km x 1 km x 100 m world over ground with
// a few buildings and masts, and a 1 km goto planned by jump point search or A* (voxelising, the
// distance field, the inflated grid, the search, the shortcut and the smoothed reference:
// planMission as `uavsim run` calls it). Target: under 50 ms. Arguments: the grid resolution in
// decimetres, and the search (1 jump point search on the grid computed where it goes, 0 A*).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "sim/mission/mission_planner.h"
#include "sim/scenario/scenario.h"

namespace {

using uavsim::sim::Scenario;

Scenario largeWorld(double resolution_m, bool jump_point) {
  Scenario s;
  s.name = "large_world";
  s.world.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1000, 1000, 100)};
  s.world.ground_height_m = 0.0;
  const auto add = [&](const std::string& name, const uavsim::sim::Shape& shape,
                       const Eigen::Vector3d& p_W) {
    uavsim::sim::WorldObject o;
    o.name = name;
    o.object_class = uavsim::sim::ObjectClass::kBuilding;
    o.shape = shape;
    o.X_WO = Eigen::Isometry3d(Eigen::Translation3d(p_W));
    s.world.objects.push_back(o);
  };
  // On and beside the straight line from start to goal, so that the search has to go round.
  add("block_1", uavsim::sim::BoxShape{{40, 40, 60}}, {200, 160, 30});
  add("block_2", uavsim::sim::BoxShape{{30, 80, 80}}, {420, 320, 40});
  add("block_3", uavsim::sim::BoxShape{{60, 20, 50}}, {650, 480, 25});
  add("mast_1", uavsim::sim::CylinderShape{2.0, 90.0}, {300, 240, 45});
  add("mast_2", uavsim::sim::CylinderShape{2.0, 90.0}, {560, 420, 45});
  s.mission.start_W = {10, 10, 30};
  s.mission.goal_W = {810, 610, 30};  // 1000 m away
  s.planner.resolution_m = resolution_m;
  s.planner.search =
      jump_point ? uavsim::planning::GridSearch::kJumpPoint : uavsim::planning::GridSearch::kAStar;
  return s;
}

void BM_PlanLargeWorld(benchmark::State& state) {
  const Scenario s = largeWorld(0.1 * static_cast<double>(state.range(0)), state.range(1) != 0);
  double nodes = 0.0, cells = 0.0;
  for (auto _ : state) {
    const uavsim::sim::MissionPlan plan = uavsim::sim::planMission(s);
    if (!plan.found()) state.SkipWithError("no path");
    nodes = static_cast<double>(plan.nodes_expanded.value_or(0));
    cells = plan.grid ? static_cast<double>(plan.grid->cellCount()) : 0.0;
    benchmark::DoNotOptimize(plan.path_length_m);
  }
  state.counters["grid_cells"] = cells;
  state.counters["nodes_expanded"] = nodes;
  // The process's peak so far: read one case alone (--benchmark_filter) for its own.
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_PlanLargeWorld)
    ->ArgNames({"res_dm", "jps"})
    ->ArgsProduct({{50, 20, 10}, {1, 0}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
