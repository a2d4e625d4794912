// What a re-plan costs on a 100 x 100 x 30 m map at 1 m (300,000 cells), a forest of 150 trees:
// the map's update, the distance field (the smoother's clearance), A*'s set-up and search, and
// the whole re-plan (sim::planOnMap with A*), fresh or with the inflation kept incrementally.
//   build/<dir>/bench/replan_bench [--benchmark_filter=...]
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "planning/astar.h"
#include "planning/distance_field.h"
#include "planning/inflated_map.h"
#include "planning/voxelize.h"
#include "sim/mission/mission_planner.h"
#include "sim/mission/world_grid.h"

namespace uavsim::sim {
namespace {

constexpr double kInflation_m = 1.5 + 0.25;  // safety radius + the f450's collision radius

struct Forest {
  planning::OccupancyGrid before;  // what the current plan knew
  planning::OccupancyGrid after;   // with three trees sensed across the straight line
  planning::OccupancyGrid band;    // above the ground
  Scenario scenario;
};

void tree(planning::OccupancyGrid& g, double x, double y) {
  const Eigen::Isometry3d X_WO(Eigen::Translation3d(x, y, 7.5));
  planning::voxelizeCylinder(g, X_WO, 0.5, 15.0);
}

const Forest& forest() {
  static const Forest f = [] {
    Scenario s;
    s.world.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 30)};
    s.world.ground_height_m = 0.0;
    s.mission.start_W = {5, 50, 5};
    s.mission.goal_W = {95, 50, 5};
    s.planner.resolution_m = 1.0;
    s.planner.safety_radius_m = 1.5;
    planning::OccupancyGrid g = planning::OccupancyGrid::fromBounds(
        s.world.bounds.min_W, s.world.bounds.max_W, s.planner.resolution_m);
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(10.0, 90.0);
    for (int i = 0; i < 150; ++i) tree(g, u(rng), u(rng));
    planning::OccupancyGrid after = g;
    for (const double y : {47.0, 50.0, 53.0}) tree(after, 50.0, y);
    planning::OccupancyGrid band = groundBand(g.geometry(), s.world.ground_height_m, kInflation_m);
    return Forest{std::move(g), std::move(after), std::move(band), std::move(s)};
  }();
  return f;
}

// The inflated grid from scratch: a distance transform and the inflation.
void BM_InflateFresh(benchmark::State& state) {
  const Forest& f = forest();
  for (auto _ : state) {
    planning::InflatedMap map(f.after, kInflation_m + 0.5, f.band);
    benchmark::DoNotOptimize(map.blocked().data().data());
  }
}
BENCHMARK(BM_InflateFresh)->Unit(benchmark::kMillisecond);

// The same grid brought up to date from the previous one: the three trees stamped.
void BM_InflateIncremental(benchmark::State& state) {
  const Forest& f = forest();
  for (auto _ : state) {
    state.PauseTiming();
    planning::InflatedMap map(f.before, kInflation_m + 0.5, f.band);
    state.ResumeTiming();
    map.update(f.after);
    benchmark::DoNotOptimize(map.blocked().data().data());
  }
}
BENCHMARK(BM_InflateIncremental)->Unit(benchmark::kMillisecond);

void BM_DistanceField(benchmark::State& state) {
  const Forest& f = forest();
  for (auto _ : state) {
    planning::DistanceField d(f.after);
    benchmark::DoNotOptimize(&d);
  }
}
BENCHMARK(BM_DistanceField)->Unit(benchmark::kMillisecond);

// A*: its set-up on the grid (move masks) and the search, start to goal around the trees.
void BM_AStarSetupAndSearch(benchmark::State& state) {
  const Forest& f = forest();
  const planning::InflatedMap map(f.after, kInflation_m + 0.5, f.band);
  for (auto _ : state) {
    planning::AStar astar(map.blocked());
    const planning::AStarResult r =
        astar.planWorld(f.scenario.mission.start_W, f.scenario.mission.goal_W);
    if (!r.found()) state.SkipWithError("no path");
    benchmark::DoNotOptimize(r.cost_m);
  }
}
BENCHMARK(BM_AStarSetupAndSearch)->Unit(benchmark::kMillisecond);

// What a re-plan does after the inflation: the distance field, the search, the smoothing.
void planFrom(const Forest& f, const planning::InflatedMap& map, benchmark::State& state) {
  const planning::DistanceField distance(map.occupancy());
  PlanningMap m;
  m.blocked = &map.blocked();
  m.distance = &distance;
  PlanStart start;
  start.p_W = f.scenario.mission.start_W;
  const MissionPlan plan = planOnMap(f.scenario, m, start);
  if (!plan.found()) state.SkipWithError("no path");
  benchmark::DoNotOptimize(plan.path_length_m);
}

// The whole re-plan the stage makes with A*: the distance field, planning, shortcut,
// smoothing and the reference; the inflated grid kept incrementally (its update included).
void BM_ReplanIncremental(benchmark::State& state) {
  const Forest& f = forest();
  for (auto _ : state) {
    state.PauseTiming();
    planning::InflatedMap map(f.before, kInflation_m + 0.5, f.band);
    state.ResumeTiming();
    map.update(f.after);
    planFrom(f, map, state);
  }
}
BENCHMARK(BM_ReplanIncremental)->Unit(benchmark::kMillisecond);

// The same with the inflated grid built afresh.
void BM_ReplanFresh(benchmark::State& state) {
  const Forest& f = forest();
  for (auto _ : state) {
    const planning::InflatedMap map(f.after, kInflation_m + 0.5, f.band);
    planFrom(f, map, state);
  }
}
BENCHMARK(BM_ReplanFresh)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavsim::sim
