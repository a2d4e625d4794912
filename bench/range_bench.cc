// Cost of the range sensor and the online map (docs/mapping.md, "Speed"):
// - rays per second of the cast on one core: Embree's packets (RayCaster, what MappingStage
//   uses), against Bullet's btCollisionWorld::rayTest (BulletRayCaster, the caster before it) and
//   FCL (0.7 has no ray query: sphere tracing on its exact broad-phase distance, the
//   ClearanceMonitor's), on the forest (batch_forest.yaml's run 0: 30 trees) and the line
//   corridor (towers, a three-conductor sagging line, trees, a building);
// - map insertions per second (rays of one scan into the OctoMap, with the grid kept in sync);
// - one 64 x 16 beam lidar scan, cast and insertion, as MappingStage takes it at 10 Hz.
// Scans are taken from 20 points along the mission's straight line, 3 m above it.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/batch/monte_carlo.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mapping/online_map.h"
#include "sim/mission/mission_geometry.h"
#include "sim/mission/world_grid.h"
#include "sim/sensors/range_sensor.h"
#include "sim/world/world_range.h"

namespace uavsim::sim {
namespace {

struct Scene {
  Scenario scenario;
  std::vector<Eigen::Vector3d> origins_W;
};

Scene forest() {
  const MonteCarloSource source(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/batch_forest.yaml",
                                {});
  Scene s{source.run(0).scenario, {}};
  return s;
}

Scene corridor() {
  Scene s{loadMission(std::string(UAVSIM_SOURCE_DIR) + "/scenarios/corridor_goto.yaml"), {}};
  return s;
}

Scene& scene(int which) {
  static Scene scenes[2] = {forest(), corridor()};
  Scene& s = scenes[which];
  if (s.origins_W.empty()) {
    const Eigen::Vector3d a = s.scenario.mission.start_W + Eigen::Vector3d(0, 0, 3);
    const Eigen::Vector3d b = s.scenario.mission.goal_W + Eigen::Vector3d(0, 0, 3);
    for (int i = 0; i < 20; ++i) s.origins_W.push_back(a + (b - a) * (i / 19.0));
  }
  return s;
}

RangeSensorParams lidar64x16() {
  RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kLidar);
  p.horizontal_beams = 64;
  p.vertical_beams = 16;
  p.max_range_m = 30.0;
  return p;
}

void BM_CastEmbree(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const RangeSensor sensor(lidar64x16(), 1);
  const RayCaster caster = worldCaster(s.scenario.world, sensor.params());
  std::vector<RayHit> hits;
  std::size_t k = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    caster.cast(s.origins_W[k++ % s.origins_W.size()], sensor.beams_S(), 30.0, hits);
    benchmark::DoNotOptimize(hits.data());
    rays += static_cast<std::int64_t>(hits.size());
  }
  state.SetItemsProcessed(rays);
  state.SetLabel(state.range(0) == 0 ? "forest, rays/s" : "line corridor, rays/s");
}
BENCHMARK(BM_CastEmbree)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CastBullet(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const RangeSensor sensor(lidar64x16(), 1);
  BulletRayCaster caster;
  addWorldToBulletCaster(s.scenario.world, sensor.params(), caster);
  std::vector<RayHit> hits;
  std::size_t k = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    caster.cast(s.origins_W[k++ % s.origins_W.size()], sensor.beams_S(), 30.0, hits);
    benchmark::DoNotOptimize(hits.data());
    rays += static_cast<std::int64_t>(hits.size());
  }
  state.SetItemsProcessed(rays);
  state.SetLabel(state.range(0) == 0 ? "forest, rays/s" : "line corridor, rays/s");
}
BENCHMARK(BM_CastBullet)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same rays by sphere tracing on FCL's exact distance: step by the clearance until it is
// below 1 mm (or the ray's end).
void BM_CastFclSphereTracing(benchmark::State& state) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const RangeSensor sensor(lidar64x16(), 1);
  ClearanceMonitor monitor(s.scenario.world, 1e-3);
  std::size_t k = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& o = s.origins_W[k++ % s.origins_W.size()];
    for (const Eigen::Vector3d& d : sensor.beams_S()) {
      double t = 0.0;
      for (int step = 0; step < 200 && t < 30.0; ++step) {
        const std::optional<double> c = monitor.query(o + t * d, 0.0).clearance_m;
        if (!c || *c < 1e-3) break;
        t += *c;
      }
      benchmark::DoNotOptimize(t);
      ++rays;
    }
  }
  state.SetItemsProcessed(rays);
  state.SetLabel(state.range(0) == 0 ? "forest, rays/s" : "line corridor, rays/s");
}
BENCHMARK(BM_CastFclSphereTracing)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One scan's rays into the map (cast beforehand), and one scan cast and inserted.
void scanAndInsert(benchmark::State& state, bool cast_too) {
  const Scene& s = scene(static_cast<int>(state.range(0)));
  const RangeSensor sensor(lidar64x16(), 1);
  const RayCaster caster = worldCaster(s.scenario.world, sensor.params());
  OnlineMap map(voxelizeWorld(knownPart(s.scenario.world), s.scenario.planner.resolution_m));
  struct Scan {
    Eigen::Vector3d origin_W;
    std::vector<Eigen::Vector3d> ends_W;
    std::vector<std::uint8_t> hit;
  };
  const auto cast = [&](const Eigen::Vector3d& o) {
    std::vector<RayHit> hits;
    caster.cast(o, sensor.beams_S(), 30.0, hits);
    Scan scan{o, {}, {}};
    for (std::size_t i = 0; i < hits.size(); ++i) {
      const bool hit = hits[i].range_m <= 30.0;
      scan.ends_W.push_back(o + (hit ? hits[i].range_m : 30.0) * sensor.beams_S()[i]);
      scan.hit.push_back(hit && hits[i].tag != kRangeTagGround);
    }
    return scan;
  };
  std::vector<Scan> scans;
  for (const Eigen::Vector3d& o : s.origins_W) scans.push_back(cast(o));
  std::size_t k = 0;
  std::int64_t rays = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& o = s.origins_W[k % scans.size()];
    if (cast_too) {
      const Scan scan = cast(o);
      map.insertScan(scan.origin_W, scan.ends_W, scan.hit);
    } else {
      const Scan& scan = scans[k % scans.size()];
      map.insertScan(scan.origin_W, scan.ends_W, scan.hit);
    }
    ++k;
    rays += static_cast<std::int64_t>(sensor.beams_S().size());
  }
  state.SetItemsProcessed(rays);
  state.SetLabel(state.range(0) == 0 ? "forest, rays/s" : "line corridor, rays/s");
}

void BM_MapInsertScan(benchmark::State& state) { scanAndInsert(state, false); }
BENCHMARK(BM_MapInsertScan)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_Scan64x16CastAndInsert(benchmark::State& state) { scanAndInsert(state, true); }
BENCHMARK(BM_Scan64x16CastAndInsert)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uavsim::sim
