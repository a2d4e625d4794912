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

// The inspection area of the study at 1 m: 101^3 cells, about 15% of them occupied (seeded),
// start and goal cells cleared. Two kinds of clutter:
//  - kBoxes: grounded axis-aligned blocks 2-12 m wide and 5-100 m tall (buildings, towers)
//    added until 15% of the volume is occupied: what a world looks like;
//  - kCells: each cell occupied with probability 0.15, independently: a stress case in which
//    the no-corner-cutting rule forbids most diagonals (a corner step needs 7 free cells, which
//    happens with probability 0.85^7 = 0.32), so the octile bound is loose.
enum Clutter { kBoxes = 0, kCells = 1 };

OccupancyGrid inspectionGrid(Clutter clutter) {
  OccupancyGrid grid(GridGeometry(Eigen::Vector3d::Zero(), 1.0, {101, 101, 101}));
  std::mt19937 rng(15);
  if (clutter == kCells) {
    std::bernoulli_distribution occupied(0.15);
    for (int64_t i = 0; i < grid.cellCount(); ++i) grid.setOccupiedAt(i, occupied(rng));
  } else {
    std::uniform_real_distribution<double> xy(0, 101), side(2, 12), height(5, 100);
    while (grid.occupiedCount() < 0.15 * grid.cellCount()) {
      const double h = height(rng);
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = Eigen::Vector3d(xy(rng), xy(rng), 0.5 * h);
      voxelizeBox(grid, X_WB, {side(rng), side(rng), h});
    }
  }
  for (const Eigen::Vector3i& c : {Eigen::Vector3i(0, 0, 0), Eigen::Vector3i(100, 100, 100),
                                   Eigen::Vector3i(0, 0, 10), Eigen::Vector3i(100, 100, 10)}) {
    grid.setOccupied(c, false);
  }
  return grid;
}

const OccupancyGrid& cachedInspectionGrid(Clutter clutter) {
  static const OccupancyGrid boxes = inspectionGrid(kBoxes);
  static const OccupancyGrid cells = inspectionGrid(kCells);
  return clutter == kBoxes ? boxes : cells;
}

// Args: clutter (0 boxes, 1 cells); query (0: corner (0,0,0) to the opposite corner
// (100,100,100); 1: the study's (0,0,10) to (100,100,10)).
void BM_AStarInspection101(benchmark::State& state) {
  const OccupancyGrid& grid = cachedInspectionGrid(static_cast<Clutter>(state.range(0)));
  AStar astar(grid);
  const bool study = state.range(1) == 1;
  const Eigen::Vector3i start(0, 0, study ? 10 : 0);
  const Eigen::Vector3i goal(100, 100, study ? 10 : 100);
  AStarResult r;
  for (auto _ : state) {
    r = astar.plan(start, goal);
    benchmark::DoNotOptimize(r.cost_m);
  }
  state.counters["occupied"] = static_cast<double>(grid.occupiedCount()) / grid.cellCount();
  state.counters["found"] = r.found();
  state.counters["cost_m"] = r.cost_m;
  state.counters["nodes_expanded"] = static_cast<double>(r.nodes_expanded);
  state.counters["expansions_per_s"] = benchmark::Counter(
      static_cast<double>(r.nodes_expanded * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AStarInspection101)
    ->ArgNames({"cells", "study"})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond);

void BM_AStarBuild101(benchmark::State& state) {
  const OccupancyGrid& grid = cachedInspectionGrid(kBoxes);
  for (auto _ : state) {
    AStar astar(grid);
    benchmark::DoNotOptimize(&astar);
  }
}
BENCHMARK(BM_AStarBuild101)->Unit(benchmark::kMillisecond);

void BM_DistanceTransform101(benchmark::State& state) {
  const OccupancyGrid& grid = cachedInspectionGrid(static_cast<Clutter>(state.range(0)));
  for (auto _ : state) {
    DistanceField field(grid);
    benchmark::DoNotOptimize(&field);
  }
}
BENCHMARK(BM_DistanceTransform101)->ArgName("cells")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A transmission-line corridor on the 101^3 grid at 1 m: lattice towers as boxes, trees as
// cylinders with spherical crowns, a yawed building, and three sagging conductors (1.5 cm) per
// span as capsule chains. What sim/ does per world.
OccupancyGrid corridorWorld() {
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
  return grid;
}

// Voxelisation, distance transform and inflation (1 m safety + 0.35 m vehicle radius).
void BM_CorridorWorldBuild(benchmark::State& state) {
  for (auto _ : state) {
    const OccupancyGrid grid = corridorWorld();
    const DistanceField field(grid);
    const OccupancyGrid blocked = field.inflate(1.35);
    benchmark::DoNotOptimize(blocked.data().data());
  }
}
BENCHMARK(BM_CorridorWorldBuild)->Unit(benchmark::kMillisecond);

// On the inflated corridor world, at the conductors' height: (0,0,26) to (100,100,26) has to
// get past the three conductors (25 - 28 m) between the towers.
void BM_AStarCorridorWorld(benchmark::State& state) {
  static const OccupancyGrid blocked = DistanceField(corridorWorld()).inflate(1.35);
  AStar astar(blocked);
  AStarResult r;
  for (auto _ : state) {
    r = astar.plan(Eigen::Vector3i(0, 0, 26), Eigen::Vector3i(100, 100, 26));
    benchmark::DoNotOptimize(r.cost_m);
  }
  state.counters["found"] = r.found();
  state.counters["cost_m"] = r.cost_m;
  state.counters["nodes_expanded"] = static_cast<double>(r.nodes_expanded);
}
BENCHMARK(BM_AStarCorridorWorld)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavsim::planning
