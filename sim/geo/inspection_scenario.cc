#include "sim/geo/inspection_scenario.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/scenario/line_stretch.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/world.h"

namespace uavsim::sim::geo {
namespace {

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << "[" << v.x() << ", " << v.y() << ", " << v.z()
      << "]";
  return out.str();
}

double segmentDistance_m(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

InspectionScenario inspectionScenario(const World& world, const InspectionScenarioOptions& o) {
  const auto first = std::find_if(world.power_lines.begin(), world.power_lines.end(),
                                  [&](const PowerLine& l) { return l.circuit == o.circuit; });
  if (first == world.power_lines.end()) {
    throw LoadError(world.file, 0, 0, "the world has no span of circuit '" + o.circuit + "'");
  }
  // The import writes the spans in the way's order: the stretch starts at the first one's end.
  StretchRequest request;
  request.circuit = o.circuit;
  request.start_W = first->from_W;
  request.circuit_key.file = world.file;
  request.circuit_key.path = "import-osm --scenario: circuit " + o.circuit;
  const std::vector<StretchSpan> stretch = lineStretch(world, request);

  std::vector<Eigen::AlignedBox2d> boxes;
  for (const WorldObject& object : world.objects) {
    if (object.object_class == ObjectClass::kHill) continue;
    const Eigen::AlignedBox3d box_W = objectBox_W(object);
    boxes.emplace_back(box_W.min().head<2>().array() - kTakeoffClear_m,
                       box_W.max().head<2>().array() + kTakeoffClear_m);
  }
  const auto clear = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d lo = world.bounds.min_W.head<2>().array() + kTakeoffClear_m;
    const Eigen::Vector2d hi = world.bounds.max_W.head<2>().array() - kTakeoffClear_m;
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return false;
    for (const Eigen::AlignedBox2d& box : boxes) {
      if (box.contains(p)) return false;
    }
    // A conductor hangs in the vertical plane of its chord: its horizontal distance is the
    // chord's (the spacing of a bundle is within the clearance's reach of it).
    for (const PowerLine& l : world.power_lines) {
      const double reach_m = kTakeoffClear_m + 0.5 * l.spacing_m * (l.conductors - 1);
      if (segmentDistance_m(p, l.from_W.head<2>(), l.to_W.head<2>()) < reach_m) return false;
    }
    return true;
  };

  InspectionScenario out;
  out.from_tower = stretch.front().from_tower;
  out.to_tower = stretch.back().to_tower;
  std::vector<std::string> towers{out.from_tower};
  for (const StretchSpan& span : stretch) towers.push_back(span.to_tower);
  const auto position = [&](const std::string& tower) -> Eigen::Vector2d {
    for (const WorldObject& object : world.objects) {
      if (object.name == tower) return object.X_WO.translation().head<2>();
    }
    throw LoadError(world.file, 0, 0, "the circuit's tower '" + tower + "' is not an object");
  };
  std::vector<Eigen::Vector2d> at;
  for (const std::string& t : towers) at.push_back(position(t));
  for (std::size_t k = 0; k < at.size(); ++k) {
    // Across the bisector of the tower's spans (along the one span at an end).
    Eigen::Vector2d along = Eigen::Vector2d::Zero();
    if (k > 0) along += (at[k] - at[k - 1]).normalized();
    if (k + 1 < at.size()) along += (at[k + 1] - at[k]).normalized();
    if (along.norm() < 1e-9) along = (at[k] - at[k - 1]).normalized();
    along.normalize();
    const Eigen::Vector2d left(-along.y(), along.x());
    std::optional<Eigen::Vector2d> chosen;
    for (double d = kTakeoffMinOffset_m; d <= kTakeoffMaxOffset_m && !chosen;
         d += kTakeoffOffsetStep_m) {
      for (const double side : {1.0, -1.0}) {
        const Eigen::Vector2d p = at[k] + side * d * left;
        if (clear(p)) {
          chosen = p;
          break;
        }
      }
    }
    if (!chosen) continue;
    const std::optional<double> ground = o.ground_z ? o.ground_z(*chosen) : world.ground_height_m;
    if (!ground) continue;
    out.takeoff_points_W.emplace_back(chosen->x(), chosen->y(), *ground + kTakeoffHeight_m);
  }
  if (out.takeoff_points_W.empty()) {
    throw LoadError(world.file, 0, 0,
                    "no tower of circuit '" + o.circuit + "' has a take-off point within " +
                        std::to_string(kTakeoffMaxOffset_m) + " m across the line clear of " +
                        "everything by " + std::to_string(kTakeoffClear_m) + " m");
  }

  std::ostringstream y;
  y << o.header << "scenario:\n  name: " << o.name << "\n  world: " << o.world_path << "\n"
    << "  mission:\n    type: inspect_line\n    start: " << fmt(out.takeoff_points_W.front())
    << "\n"
    << "    circuit: " << o.circuit << "\n    from_tower: " << out.from_tower
    << "\n    to_tower: " << out.to_tower << "\n    standoff: 5.0\n    height_offset: 2.0\n"
    << "    reserve_pct: " << o.reserve_pct << "\n    takeoff_points:\n";
  for (const Eigen::Vector3d& p : out.takeoff_points_W) y << "      - " << fmt(p) << "\n";
  y << "  planner: {type: astar, resolution: 2.5, safety_radius: 1.5}\n"
    << "  trajectory: {max_speed: 3.0, max_accel: 1.5}\n"
    << "  disturbances:\n    sensors:\n      range: {type: lidar}\n"
    << "  replanning: {enabled: true}\n"
    << "  sim: {max_time: " << o.max_time_s << ", seed: 1}\n"
    << "  success: {goal_tolerance: 0.5, min_clearance: 0.5}\n";
  out.yaml = y.str();
  return out;
}

}  // namespace uavsim::sim::geo
