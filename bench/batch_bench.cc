// Monte Carlo batches: 1000 flights of scenarios/batch_forest.yaml (100 m field, 30
// trees planted anew per run, sampled wind and mass) on --jobs 1 and 2; what sharing
// the clearance BVHs saves in a mesh world; the per-run costs a batch adds to a flight.
//   batch_bench --benchmark_filter=Forest        the 1000-flight figures (minutes)
//   UAVSIM_BATCH_BENCH_RUNS=100 batch_bench      a quicker look
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "sim/batch/batch_runner.h"
#include "sim/batch/monte_carlo.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/flight/flight.h"
#include "sim/mission/mission_geometry.h"

namespace {

namespace fs = std::filesystem;
using uavsim::sim::BatchOptions;

const std::string kForest = UAVSIM_SOURCE_DIR "/scenarios/batch_forest.yaml";
const std::string kInspection = UAVSIM_SOURCE_DIR "/scenarios/inspection_astar.yaml";

long long forestRuns() {
  const char* env = std::getenv("UAVSIM_BATCH_BENCH_RUNS");
  return env ? std::atoll(env) : 1000;
}

fs::path freshDir() {
  std::random_device rd;
  const fs::path dir = fs::temp_directory_path() / ("uavsim_batch_bench_" + std::to_string(rd()));
  fs::remove_all(dir);
  return dir;
}

void runBatchOnce(benchmark::State& state, BatchOptions o, long long runs) {
  double success = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    o.out_dir = freshDir();
    state.ResumeTiming();
    const uavsim::sim::BatchOutcome outcome = uavsim::sim::runBatch(o);
    state.PauseTiming();
    success = 1.0 - static_cast<double>(outcome.progress.failures) /
                        static_cast<double>(outcome.progress.total);
    fs::remove_all(o.out_dir);
    state.ResumeTiming();
  }
  state.counters["runs"] = static_cast<double>(runs);
  state.counters["success_rate"] = success;
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsIterationInvariantRate);
}

// The benchmark: 1000 flights, target <= 60 s on 2 cores, jobs 2 >= 1.8x jobs 1.
void BM_ForestBatch(benchmark::State& state) {
  BatchOptions o;
  o.scenario_path = kForest;
  o.jobs = static_cast<int>(state.range(0));
  o.sets = {{"monte_carlo.runs", std::to_string(forestRuns())}};
  runBatchOnce(state, o, forestRuns());
}
BENCHMARK(BM_ForestBatch)
    ->ArgName("jobs")
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

// 8 inspection flights (mesh world, no random obstacles) with the clearance geometry
// built once per batch (1) or once per run (0).
void BM_InspectionBatchSharing(benchmark::State& state) {
  BatchOptions o;
  o.scenario_path = kInspection;
  o.jobs = 1;
  o.sets = {{"monte_carlo.runs", "8"}};
  o.share_world_data = state.range(0) != 0;
  runBatchOnce(state, o, 8);
}
BENCHMARK(BM_InspectionBatchSharing)
    ->ArgName("shared")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// What sharing saves per run: building the clearance geometry of the inspection world.
void BM_InspectionClearanceGeometry(benchmark::State& state) {
  const uavsim::sim::Scenario s = uavsim::sim::loadMission(kInspection);
  for (auto _ : state) {
    uavsim::sim::ClearanceMonitor::Geometry g(s.world);
    benchmark::DoNotOptimize(g.entryCount());
  }
}
BENCHMARK(BM_InspectionClearanceGeometry)->Unit(benchmark::kMillisecond);

// The per-run costs a batch adds before flying: building run K (the scenario with the
// sampled values, its mission geometry, planting the trees) ...
void BM_ForestMakeRun(benchmark::State& state) {
  const uavsim::sim::MonteCarloSource source(kForest, {});
  std::int64_t k = 0;
  for (auto _ : state) {
    const uavsim::sim::MonteCarloRun run = source.run(k++);
    benchmark::DoNotOptimize(run.scenario.world.objects.size());
  }
}
BENCHMARK(BM_ForestMakeRun)->Unit(benchmark::kMillisecond);

// ... and, for comparison, one forest flight (plan, grid, flight loop).
void BM_ForestFlight(benchmark::State& state) {
  const uavsim::sim::MonteCarloSource source(kForest, {});
  std::int64_t k = 0;
  double sim_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const uavsim::sim::MonteCarloRun run = source.run(k++);
    state.ResumeTiming();
    sim_s += uavsim::sim::fly(run.scenario).sim_time_s;
  }
  state.counters["sim_s_per_flight"] =
      benchmark::Counter(sim_s, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ForestFlight)->Unit(benchmark::kMillisecond);

}  // namespace
