// A* on the Moving AI Complex map and on a 101^3 inspection-area grid, plus the grid build and
// the distance transform of that grid.
//   build/<dir>/bench/astar_bench [--benchmark_filter=...]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "planning/astar.h"
#include "planning/distance_field.h"
#include "planning/movingai.h"
#include "planning/voxelize.h"

namespace uavsim::planning {
namespace {

const std::string kComplex = std::string(UAVSIM_SHARED_DIR) + "/external/movingai3d/Complex.3dmap";

struct ComplexData {
  OccupancyGrid grid;
  MovingAiScenario scenario;
  std::vector<size_t> sample;
};

const ComplexData& complexData() {
  static const ComplexData data = [] {
    ComplexData d{loadMovingAiMap(kComplex), loadMovingAiScenario(kComplex + ".3dscen"), {}};
    // A fixed seeded sample of 1000 distinct problems (the same rule as the tests').
    std::mt19937_64 rng(20240611);
    std::vector<bool> taken(d.scenario.problems.size(), false);
    while (d.sample.size() < 1000) {
      const size_t i = rng() % d.scenario.problems.size();
      if (!taken[i]) {
        taken[i] = true;
        d.sample.push_back(i);
      }
    }
    return d;
  }();
  return data;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double rank = p * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (rank - lo) * (v[hi] - v[lo]);
}

void BM_AStarComplexSample(benchmark::State& state) {
  const ComplexData& data = complexData();
  AStar astar(data.grid);
  std::vector<double> times_ms;
  int64_t expanded = 0;
  int mismatches = 0;
  for (auto _ : state) {
    times_ms.clear();
    expanded = 0;
    mismatches = 0;
    for (const size_t i : data.sample) {
      const MovingAiProblem& p = data.scenario.problems[i];
      const AStarResult r = astar.plan(p.start, p.goal);
      times_ms.push_back(r.time_ms);
      expanded += r.nodes_expanded;
      if (!r.found() || std::abs(r.cost_m - p.optimal_cost) > 1e-4) ++mismatches;
    }
  }
  double total_ms = 0;
  for (double t : times_ms) total_ms += t;
  state.counters["p50_ms"] = percentile(times_ms, 0.5);
  state.counters["p95_ms"] = percentile(times_ms, 0.95);
  state.counters["max_ms"] = percentile(times_ms, 1.0);
  state.counters["mean_ms"] = total_ms / times_ms.size();
  state.counters["expansions_per_s"] = expanded / (total_ms * 1e-3);
  state.counters["mean_expanded"] = static_cast<double>(expanded) / times_ms.size();
  state.counters["mismatches"] = mismatches;
}
BENCHMARK(BM_AStarComplexSample)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_AStarBuildComplex(benchmark::State& state) {
  const ComplexData& data = complexData();
  for (auto _ : state) {
    AStar astar(data.grid);
    benchmark::DoNotOptimize(&astar);
  }
}
BENCHMARK(BM_AStarBuildComplex)->Unit(benchmark::kMillisecond);

// The inspection area of the study at 1 m: 101^3 cells, about 15% of them occupied at random
// (seeded), with the start and goal cells cleared.
OccupancyGrid randomInspectionGrid() {
  OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {101, 101, 101}));
  std::mt19937 rng(15);
  std::bernoulli_distribution occupied(0.15);
  for (int64_t i = 0; i < grid.cellCount(); ++i) grid.setOccupiedAt(i, occupied(rng));
  for (const Eigen::Vector3i& c : {Eigen::Vector3i(0, 0, 0), Eigen::Vector3i(100, 100, 100),
                                   Eigen::Vector3i(0, 0, 10), Eigen::Vector3i(100, 100, 10)}) {
    grid.setOccupied(c, false);
  }
  return grid;
}

// Args: goal z (the start is (0, 0, z) too): 0 goes corner to opposite corner through the
// volume, (100,100,100); 10 is the study's (0,0,10) -> (100,100,10).
void BM_AStarInspection101(benchmark::State& state) {
  static const OccupancyGrid grid = randomInspectionGrid();
  AStar astar(grid);
  const int z = static_cast<int>(state.range(0));
  const Eigen::Vector3i start(0, 0, z);
  const Eigen::Vector3i goal(100, 100, z == 0 ? 100 : z);
  AStarResult r;
  for (auto _ : state) {
    r = astar.plan(start, goal);
    benchmark::DoNotOptimize(r.cost_m);
  }
  state.counters["found"] = r.found();
  state.counters["cost_m"] = r.cost_m;
  state.counters["nodes_expanded"] = static_cast<double>(r.nodes_expanded);
}
BENCHMARK(BM_AStarInspection101)->Arg(0)->Arg(10)->Unit(benchmark::kMillisecond);

void BM_DistanceTransform101(benchmark::State& state) {
  static const OccupancyGrid grid = randomInspectionGrid();
  for (auto _ : state) {
    DistanceField field(grid);
    benchmark::DoNotOptimize(&field);
  }
}
BENCHMARK(BM_DistanceTransform101)->Unit(benchmark::kMillisecond);

// A transmission-line corridor on the 101^3 grid at 1 m: lattice towers as boxes, trees as
// cylinders with spherical crowns, a building, sagging conductors as capsule chains; then the
// distance transform and the inflation (1 m safety + 0.35 m vehicle). What sim/ does per world.
void BM_InspectionWorldBuild(benchmark::State& state) {
  for (auto _ : state) {
    OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {101, 101, 101}));
    std::vector<Eigen::Vector3d> tower_tops;
    for (int t = 0; t < 4; ++t) {
      const Eigen::Vector3d base(12.0 + 25.0 * t, 50.0, 0.0);
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = base + Eigen::Vector3d(0, 0, 15);
      voxelizeBox(grid, X_WB, {3, 3, 30});
      tower_tops.push_back(base + Eigen::Vector3d(0, 0, 28));
    }
    for (int i = 0; i < 3; ++i) {
      for (size_t t = 0; t + 1 < tower_tops.size(); ++t) {
        const Eigen::Vector3d a = tower_tops[t] + Eigen::Vector3d(0, 2.0 * (i - 1), 0);
        const Eigen::Vector3d b = tower_tops[t + 1] + Eigen::Vector3d(0, 2.0 * (i - 1), 0);
        Eigen::Vector3d prev = a;
        for (int s = 1; s <= 20; ++s) {  // a parabola close to the catenary, 3 m sag
          const double u = s / 20.0;
          const Eigen::Vector3d p = a + u * (b - a) - Eigen::Vector3d(0, 0, 12.0 * u * (1 - u));
          voxelizeCapsule(grid, prev, p, 0.015);
          prev = p;
        }
      }
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> xy(5, 95);
    for (int t = 0; t < 40; ++t) {
      Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
      const double x = xy(rng), y = xy(rng);
      X_WC.translation() = Eigen::Vector3d(x, y, 3);
      voxelizeCylinder(grid, X_WC, 0.3, 6);
      voxelizeSphere(grid, Eigen::Vector3d(x, y, 7), 2.5);
    }
    Eigen::Isometry3d X_WH = Eigen::Isometry3d(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()));
    X_WH.translation() = Eigen::Vector3d(70, 20, 6);
    voxelizeBox(grid, X_WH, {10, 8, 12});
    const DistanceField field(grid);
    const OccupancyGrid blocked = field.inflate(1.35);
    benchmark::DoNotOptimize(blocked.data().data());
  }
}
BENCHMARK(BM_InspectionWorldBuild)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavsim::planning
