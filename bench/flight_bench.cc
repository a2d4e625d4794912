// The flight loop: simulated seconds per wall second (real-time factor) of a
// straight goto in an empty world, and of a hover; what the EKF, light turbulence and a
// reactive layer tracking three moving obstacles cost; and the shipped scenarios that use
// them (loaded from scenarios/, so the numbers are the users'), re-planning among them.
#include <benchmark/benchmark.h>

#include "control/cascade_gains.h"
#include "sim/flight.h"
#include "sim/mission_geometry.h"
#include "sim/scenario/scenario.h"

namespace {

using uavsim::sim::Scenario;

Scenario emptyWorld(const Eigen::Vector3d& start_W, const Eigen::Vector3d& goal_W, bool ground) {
  Scenario s;
  s.name = "bench";
  s.world.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 100)};
  if (ground) s.world.ground_height_m = 0.0;
  s.mission.start_W = start_W;
  s.mission.goal_W = goal_W;
  s.controller.gains = uavsim::control::cascadePreset();
  s.sim.max_time_s = 60.0;
  return s;
}

void run(benchmark::State& state, const Scenario& s) {
  double sim_s = 0.0, wall_s = 0.0, control_us = 0.0;
  std::size_t flights = 0;
  for (auto _ : state) {
    const uavsim::sim::FlightResult r = uavsim::sim::fly(s);
    benchmark::DoNotOptimize(r.energy_wh);
    sim_s += r.sim_time_s;
    wall_s += r.wall_time_s;
    control_us += r.control_step_us_mean;
    ++flights;
  }
  state.counters["real_time_factor"] = sim_s / wall_s;
  state.counters["sim_s_per_flight"] = sim_s / static_cast<double>(flights);
  state.counters["control_step_us"] = control_us / static_cast<double>(flights);
}

void BM_GotoEmptyWorld(benchmark::State& state) {
  run(state, emptyWorld({10, 10, 10}, {40, 30, 15}, false));
}
BENCHMARK(BM_GotoEmptyWorld)->Unit(benchmark::kMillisecond);

void BM_GotoOverGround(benchmark::State& state) {
  run(state, emptyWorld({10, 10, 10}, {40, 30, 15}, true));
}
BENCHMARK(BM_GotoOverGround)->Unit(benchmark::kMillisecond);

void BM_Hover20s(benchmark::State& state) {
  Scenario s = emptyWorld({50, 50, 10}, {50, 50, 10}, false);
  s.success.settle_time_s = 20.0;
  run(state, s);
}
BENCHMARK(BM_Hover20s)->Unit(benchmark::kMillisecond);

void BM_GotoWithEkf(benchmark::State& state) {
  Scenario s = emptyWorld({10, 10, 10}, {40, 30, 15}, true);
  s.controller.estimator = uavsim::sim::Estimator::kEkf;
  s.disturbances.sensors.gps = {0.02, 10.0, 0.05, 0.0};
  s.disturbances.sensors.imu = {500.0, 0.003, 0.05, 0.0, 0.0};
  run(state, s);
}
BENCHMARK(BM_GotoWithEkf)->Unit(benchmark::kMillisecond);

void BM_GotoInLightTurbulence(benchmark::State& state) {
  Scenario s = emptyWorld({10, 10, 10}, {40, 30, 15}, true);
  s.disturbances.wind.mean_mps = {2, 0, 0};
  s.disturbances.wind.turbulence = uavsim::sim::Turbulence::kLight;
  s.success.goal_tolerance_m = 1.0;
  run(state, s);
}
BENCHMARK(BM_GotoInLightTurbulence)->Unit(benchmark::kMillisecond);

void BM_ShippedScenario(benchmark::State& state, const char* file) {
  run(state, uavsim::sim::loadMission(std::string(UAVSIM_SOURCE_DIR "/scenarios/") + file));
}
BENCHMARK_CAPTURE(BM_ShippedScenario, landing_apf_aco, "landing_apf_aco.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShippedScenario, corridor_birds, "corridor_birds.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShippedScenario, corridor_goto, "corridor_goto.yaml")
    ->Unit(benchmark::kMillisecond);
// A 64 x 16 beam lidar at 10 Hz mapping six unknown trees, and re-planning around them.
BENCHMARK_CAPTURE(BM_ShippedScenario, replan_forest, "replan_forest.yaml")
    ->Unit(benchmark::kMillisecond);

}  // namespace
