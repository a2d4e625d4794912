// Cost of one clearance step (ClearanceMonitor::query) along a flight sampled at 100 Hz,
// with the bounds and exhaustively, and the share of exact distance computations the
// bounds save. Budget: a flight at 100 Hz clearance with a real-time factor above 1000
// leaves about 5 us per query.
//
// Worlds: (a) 50 boxes, two real lattice towers (radio_tower, 4.9k triangles, one BVH),
// the real terrain (cpr_inspection_world, 5.8k) and a generated 20k-triangle hill;
// (b) the line corridor: two towers carrying a three-conductor sagging line, trees and
// an office block along it, flown as an inspection pass at 5 m standoff.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "sim/clearance/clearance_monitor.h"
#include "sim/model/world.h"
#include "sim/physics/vehicle_params.h"
#include "sim/scenario/catenary.h"
#include "sim/scenario/mesh_loader.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {
namespace {

constexpr double kClearanceHz = 100.0;
constexpr double kSpeed_mps = 3.0;

std::string sharedMesh(const std::string& folder, const std::string& file) {
  return std::string(UAVSIM_SHARED_DIR) + "/external/meshes/" + folder + "/" + file;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p_W, double yaw_rad = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = p_W;
  return X;
}

// A mesh object standing on z = 0 with its footprint centred on base_W.
WorldObject standing(const std::string& name, ObjectClass c,
                     const std::shared_ptr<const TriangleMesh>& mesh, const Eigen::Vector3d& base_W,
                     double yaw_rad = 0.0) {
  const Eigen::AlignedBox3d box = mesh->bounds();
  const Eigen::Vector3d offset_O(-box.center().x(), -box.center().y(), -box.min().z());
  WorldObject o;
  o.name = name;
  o.object_class = c;
  o.shape = MeshShape{"", Eigen::Vector3d::Ones(), mesh};
  o.X_WO = pose(base_W, yaw_rad) * Eigen::Translation3d(offset_O);
  return o;
}

// A smooth hill z = h exp(-r^2 / s^2) on an n x n grid: 2 n^2 triangles.
std::shared_ptr<const TriangleMesh> hill(int n, double size_m, double height_m) {
  auto m = std::make_shared<TriangleMesh>();
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = size_m * (static_cast<double>(i) / n - 0.5);
      const double y = size_m * (static_cast<double>(j) / n - 0.5);
      const double s = 0.3 * size_m;
      m->vertices_m.emplace_back(x, y, height_m * std::exp(-(x * x + y * y) / (s * s)));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m->triangles.emplace_back(a, b, d);
      m->triangles.emplace_back(a, d, c);
    }
  }
  return m;
}

PowerLine catenaryLine(const std::string& name, const Eigen::Vector3d& from_W,
                       const Eigen::Vector3d& to_W, double sag_m, int conductors,
                       double spacing_m) {
  PowerLine line;
  line.name = name;
  line.from_W = from_W;
  line.to_W = to_W;
  line.sag_m = sag_m;
  line.conductors = conductors;
  line.spacing_m = spacing_m;
  const Eigen::Vector3d along = (to_W - from_W).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(along).normalized();
  for (int c = 0; c < conductors; ++c) {
    const Eigen::Vector3d shift = (c - 0.5 * (conductors - 1)) * spacing_m * across;
    const std::vector<Eigen::Vector3d> points =
        Catenary(from_W + shift, to_W + shift, sag_m).polyline(1.0);
    for (std::size_t i = 1; i < points.size(); ++i) {
      line.capsules.push_back({points[i - 1], points[i], line.radius_m});
    }
    line.conductor_points_W.push_back(points);
  }
  return line;
}

World boxesAndMeshesWorld() {
  World w;
  w.name = "boxes_and_meshes";
  w.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(200, 200, 60)};
  w.ground_height_m = 0.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> size(2.0, 8.0), yaw(0.0, 3.14);
  for (int i = 0; i < 50; ++i) {  // a 10 x 5 block of buildings in x [10, 190], y [10, 90]
    const Eigen::Vector3d s(size(rng), size(rng), 2.0 * size(rng));
    WorldObject o;
    o.name = "box_" + std::to_string(i);
    o.object_class = ObjectClass::kBuilding;
    o.shape = BoxShape{s};
    o.X_WO = pose({10.0 + 20.0 * (i % 10), 10.0 + 20.0 * (i / 10), 0.5 * s.z()}, yaw(rng));
    w.objects.push_back(o);
  }
  const auto tower = loadMesh(sharedMesh("radio_tower", "radio_tower.dae"));
  w.objects.push_back(standing("tower_1", ObjectClass::kTower, tower, {60, 130, 0}));
  w.objects.push_back(standing("tower_2", ObjectClass::kTower, tower, {140, 130, 0}, 0.5));
  const auto terrain = loadMesh(sharedMesh("cpr_inspection_world", "inspection_world.dae"));
  w.objects.push_back(standing("terrain", ObjectClass::kHill, terrain, {40, 170, -6}));
  w.objects.push_back(standing("hill", ObjectClass::kHill, hill(100, 60, 15), {160, 170, 0}));
  return w;
}

World corridorWorld() {
  World w;
  w.name = "corridor";
  w.bounds = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(100, 100, 60)};
  w.ground_height_m = 0.0;
  const auto tower = loadMesh(sharedMesh("radio_tower", "radio_tower.dae"));
  const auto oak = loadMesh(sharedMesh("oak_tree", "oak_tree.dae"));
  const auto pine = loadMesh(sharedMesh("pine_tree", "pine_tree.dae"));
  const auto office = loadMesh(sharedMesh("office_building", "office_building.dae"));
  w.objects.push_back(standing("tower_1", ObjectClass::kTower, tower, {15, 50, 0}));
  w.objects.push_back(standing("tower_2", ObjectClass::kTower, tower, {85, 50, 0}));
  for (int i = 0; i < 8; ++i) {
    const bool is_oak = i % 2 == 0;
    w.objects.push_back(standing("tree_" + std::to_string(i), ObjectClass::kTree,
                                 is_oak ? oak : pine,
                                 {25.0 + 7.0 * i, (i % 4 < 2) ? 38.0 : 63.0, 0}, 0.7 * i));
  }
  w.objects.push_back(standing("office", ObjectClass::kBuilding, office, {50, 85, 0}));
  // Attached 30 m up on the towers' axis, 70 m span, 1.5 m sag, 3 m between phases.
  w.power_lines.push_back(catenaryLine("line_a", {15, 50, 30}, {85, 50, 30}, 1.5, 3, 3.0));
  return w;
}

// Positions at 100 Hz along a polyline flown at constant speed (closed, so that the
// benchmark can loop over it without a jump).
std::vector<Eigen::Vector3d> sampledPath(const std::vector<Eigen::Vector3d>& corners) {
  std::vector<Eigen::Vector3d> out;
  const double step_m = kSpeed_mps / kClearanceHz;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector3d& a = corners[i];
    const Eigen::Vector3d& b = corners[(i + 1) % corners.size()];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step_m));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

// Along three streets between the rows of boxes, past the towers, over the hill and
// the terrain, and back.
std::vector<Eigen::Vector3d> boxesPath() {
  return sampledPath({{0, 20, 5},
                      {200, 20, 5},
                      {200, 40, 8},
                      {0, 40, 8},
                      {0, 60, 4},
                      {200, 60, 4},
                      {200, 100, 10},
                      {60, 120, 20},
                      {140, 122, 30},
                      {160, 170, 18},
                      {40, 170, 12},
                      {0, 100, 5}});
}

// An inspection pass 5 m beside the line and 2 m above its attachments, from tower to
// tower and back at the height of the trees.
std::vector<Eigen::Vector3d> corridorPath() {
  return sampledPath({{25, 55, 32}, {75, 55, 32}, {75, 45, 8}, {25, 45, 8}});
}

int partCount(const World& world) {
  int parts = static_cast<int>(world.objects.size() + world.landing_pads.size());
  for (const PowerLine& l : world.power_lines) parts += static_cast<int>(l.capsules.size());
  return parts;
}

void report(benchmark::State& state, const World& world, const ClearanceMonitor::Stats& st,
            const std::vector<CollisionEvent>& collisions) {
  const double queries = static_cast<double>(st.queries);
  const int parts = partCount(world);
  state.counters["parts"] = parts;
  state.counters["exact_per_query"] = static_cast<double>(st.exact) / queries;
  state.counters["exact_saved"] = 1.0 - static_cast<double>(st.exact) / (queries * parts);
  state.counters["collisions"] = static_cast<double>(collisions.size());
}

// Steady state: one monitor queried along the path lap after lap, so most queries see
// minima that are already set.
void runSteady(benchmark::State& state, const World& world,
               const std::vector<Eigen::Vector3d>& path) {
  const auto mode = static_cast<ClearanceMonitor::Mode>(state.range(0));
  const ClearanceMonitor::Geometry geometry(world);
  ClearanceMonitor monitor(geometry, vehiclePreset("f450").collision_radius_m, mode);
  std::size_t i = 0;
  double t_s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(monitor.query(path[i], t_s).clearance_m);
    if (++i == path.size()) i = 0;
    t_s += 1.0 / kClearanceHz;
  }
  report(state, world, monitor.stats(), monitor.collisions());
}

// One flight: a fresh monitor per lap (the first query computes every part, approached
// objects keep lowering their minima), as the flight loop sees it. sim_s_per_s is the
// real-time factor clearance alone would allow.
void runFlight(benchmark::State& state, const World& world,
               const std::vector<Eigen::Vector3d>& path) {
  const ClearanceMonitor::Geometry geometry(world);
  ClearanceMonitor::Stats total;
  std::vector<CollisionEvent> collisions;
  for (auto _ : state) {
    ClearanceMonitor monitor(geometry, vehiclePreset("f450").collision_radius_m);
    for (std::size_t i = 0; i < path.size(); ++i) {
      benchmark::DoNotOptimize(monitor.query(path[i], i / kClearanceHz).clearance_m);
    }
    total.queries += monitor.stats().queries;
    total.exact += monitor.stats().exact;
    collisions = monitor.collisions();
  }
  report(state, world, total, collisions);
  const double flight_s = path.size() / kClearanceHz;
  state.counters["sim_s_per_flight"] = flight_s;
  state.counters["sim_s_per_s"] =
      benchmark::Counter(flight_s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["query_time"] = benchmark::Counter(
      static_cast<double>(path.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const World& boxesWorld() {
  static const World world = boxesAndMeshesWorld();
  return world;
}
const World& corridor() {
  static const World world = corridorWorld();
  return world;
}

void BM_BoxesAndMeshesSteady(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> path = boxesPath();
  runSteady(state, boxesWorld(), path);
}
BENCHMARK(BM_BoxesAndMeshesSteady)
    ->ArgName("exhaustive")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

void BM_BoxesAndMeshesFlight(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> path = boxesPath();
  runFlight(state, boxesWorld(), path);
}
BENCHMARK(BM_BoxesAndMeshesFlight)->Unit(benchmark::kMillisecond);

void BM_CorridorSteady(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> path = corridorPath();
  runSteady(state, corridor(), path);
}
BENCHMARK(BM_CorridorSteady)->ArgName("exhaustive")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_CorridorFlight(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> path = corridorPath();
  runFlight(state, corridor(), path);
}
BENCHMARK(BM_CorridorFlight)->Unit(benchmark::kMillisecond);

// The project's own corridor, worlds/line_corridor.yaml (lattice towers, three phases
// and two earth wires, trees, a substation, a shed), flown as an inspection pass 5 m
// beyond the outer phase, 2 m above the attachments, and back below the line at tree
// height.
void BM_ShippedCorridorFlight(benchmark::State& state) {
  static const World world =
      loadWorld(std::string(UAVSIM_SOURCE_DIR) + "/worlds/line_corridor.yaml");
  static const std::vector<Eigen::Vector3d> path =
      sampledPath({{30, 59, 27.5}, {70, 59, 27.5}, {70, 50, 8}, {30, 50, 8}});
  runFlight(state, world, path);
}
BENCHMARK(BM_ShippedCorridorFlight)->Unit(benchmark::kMillisecond);

// One real mesh alone, the vehicle circling it at a fixed gap beyond its footprint: the
// cost of an exact mesh distance, the monitor's own BVH descent (exhaustive:0) against
// FCL's sphere-mesh distance (exhaustive:1).
void BM_MeshDistance(benchmark::State& state) {
  static const std::vector<std::pair<std::string, std::string>> kMeshes = {
      {"pine_tree", "pine_tree.dae"},
      {"oak_tree", "oak_tree.dae"},
      {"radio_tower", "radio_tower.dae"},
      {"office_building", "office_building.dae"},
      {"cpr_inspection_world", "inspection_world.dae"}};
  const auto& [folder, file] = kMeshes.at(state.range(0));
  const std::shared_ptr<const TriangleMesh> mesh = loadMesh(sharedMesh(folder, file));
  World world;
  world.objects.push_back(standing(folder, ObjectClass::kGeneric, mesh, {0, 0, 0}));
  ClearanceMonitor monitor(world, vehiclePreset("f450").collision_radius_m,
                           static_cast<ClearanceMonitor::Mode>(state.range(2)));
  const Eigen::AlignedBox3d box = mesh->bounds();
  const double ring_m = 0.5 * box.sizes().head<2>().norm() + static_cast<double>(state.range(1));
  const double z_m = 0.5 * box.sizes().z();
  std::int64_t i = 0;
  for (auto _ : state) {
    const double a = kSpeed_mps / kClearanceHz * static_cast<double>(i++) / ring_m;
    const Eigen::Vector3d p_W(ring_m * std::cos(a), ring_m * std::sin(a), z_m);
    benchmark::DoNotOptimize(monitor.query(p_W, 0.0).clearance_m);
  }
  state.SetLabel(folder + " " + std::to_string(mesh->triangles.size()) + " triangles");
}
BENCHMARK(BM_MeshDistance)
    ->ArgNames({"mesh", "gap_m", "exhaustive"})
    ->ArgsProduct({{0, 1, 2, 3, 4}, {2, 5, 30}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

// Building the FCL geometry: one BVH per distinct mesh.
void BM_GeometryBuild(benchmark::State& state) {
  const World& world = state.range(0) == 0 ? boxesWorld() : corridor();
  for (auto _ : state) {
    const ClearanceMonitor::Geometry geometry(world);
    benchmark::DoNotOptimize(geometry.bvhCount());
  }
}
BENCHMARK(BM_GeometryBuild)->ArgName("corridor")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uavsim::sim
