#include "sim/mission/mission_geometry.h"

#include "sim/mission/pass_pieces.h"
#include "sim/mission/tower_pattern.h"
#include "sim/scenario/mesh_inside.h"
#include "sim/scenario/sortie_plan.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace uavsim::sim {
namespace {

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

// Start and goal must lie outside every obstacle inflated by the safety radius plus the
// vehicle's radius (the ground is checked with the vehicle radius alone, by
// checkInWorld): the planner could not leave or reach them otherwise.
void checkClearOfObstacles(const Scenario& sc, const MissionKeys& keys,
                           const ClearanceMonitor::Geometry& geometry) {
  if (sc.world.objects.empty() && sc.world.power_lines.empty() && sc.world.landing_pads.empty()) {
    return;
  }
  const double inflation_m = planningInflation_m(sc);
  ClearanceMonitor monitor(geometry, inflation_m);
  if (sc.world.ground_height_m) monitor.setIgnored("ground");
  const auto check = [&](const KeyLocation& key, const Eigen::Vector3d& p_W) {
    // The clearance of a point deep inside a mesh is the distance to its surface: a
    // closed mesh (or voxel solid) needs the inside test.
    for (const WorldObject& o : sc.world.objects) {
      if (insideSolid(o, p_W)) {
        key.fail(fmt(p_W) + " is inside " + std::string(objectClassName(o.object_class)) + " '" +
                 o.name + "' (inside its closed surface)");
      }
    }
    const ClearanceMonitor::Sample sample = monitor.query(p_W, 0.0);
    if (!sample.clearance_m || *sample.clearance_m > 0.0) return;
    const ObjectClearance& near = monitor.clearances()[sample.nearest];
    std::ostringstream msg;
    const double distance_m = *sample.clearance_m + inflation_m;
    msg << fmt(p_W) << " is inside " << near.object_class << " '" << near.name
        << "' inflated by safety_radius + vehicle radius = " << inflation_m << " m (";
    if (distance_m < 0.0) {
      msg << "it is " << -distance_m << " m inside the object itself)";
    } else {
      msg << "it is " << distance_m << " m from it)";
    }
    key.fail(msg.str());
  };
  check(keys.start, sc.mission.start_W);
  if (sc.mission.type == MissionType::kGoto) check(keys.goal, sc.mission.goal_W);
  for (std::size_t i = 0; i < sc.mission.waypoints.size() && i < keys.waypoints.size(); ++i) {
    check(keys.waypoints[i], sc.mission.waypoints[i].p_W);
  }
}

// The inspection pass beside a power line (Mission::track_W). The conductors' polylines are
// resampled about every metre; at each station the pass point is standoff beyond the
// outermost conductor on the start's side, horizontally across the line, and height_offset
// above it. Points closer than safety_radius to anything are dropped from both ends; one
// blocked in between is an error (the pass would run through it), as is a pass with fewer
// than two points.
std::vector<Eigen::Vector3d> inspectionTrack(const Scenario& sc, const MissionKeys& keys,
                                             const ClearanceMonitor::Geometry& geometry) {
  const PowerLine& line = *sc.world.findLine(sc.mission.line);
  Eigen::Vector3d along_W = line.to_W - line.from_W;
  along_W.z() = 0.0;
  if (along_W.norm() < 1e-6) {
    keys.line.fail("line '" + line.name + "' is vertical: no side to inspect it from");
  }
  along_W.normalize();
  Eigen::Vector3d across_W = Eigen::Vector3d::UnitZ().cross(along_W);
  if ((sc.mission.start_W - line.from_W).dot(across_W) < 0.0) across_W = -across_W;

  // Stations: fractions of each conductor's polyline, so conductors of any sampling align.
  const double span_m = (line.to_W - line.from_W).norm();
  const int stations = std::max(2, static_cast<int>(std::ceil(span_m)) + 1);
  const auto pointAt = [](const std::vector<Eigen::Vector3d>& poly, double f) {
    const double x = f * static_cast<double>(poly.size() - 1);
    const std::size_t i = std::min(poly.size() - 2, static_cast<std::size_t>(x));
    return Eigen::Vector3d(poly[i] + (x - static_cast<double>(i)) * (poly[i + 1] - poly[i]));
  };
  std::vector<Eigen::Vector3d> track_W;
  for (int k = 0; k < stations; ++k) {
    const double f = static_cast<double>(k) / (stations - 1);
    std::optional<Eigen::Vector3d> outer_W;
    for (const std::vector<Eigen::Vector3d>& conductor : line.conductor_points_W) {
      if (conductor.size() < 2) continue;
      const Eigen::Vector3d p_W = pointAt(conductor, f);
      if (!outer_W || p_W.dot(across_W) > outer_W->dot(across_W)) outer_W = p_W;
    }
    if (!outer_W) break;
    track_W.push_back(*outer_W + sc.mission.standoff_m * across_W +
                      sc.mission.height_offset_m * Eigen::Vector3d::UnitZ());
  }
  // From the end nearer the start.
  if (track_W.size() >= 2 && (track_W.back() - sc.mission.start_W).norm() <
                                 (track_W.front() - sc.mission.start_W).norm()) {
    std::reverse(track_W.begin(), track_W.end());
  }

  const double inflation_m = planningInflation_m(sc);
  ClearanceMonitor monitor(geometry, inflation_m);
  const auto blocker = [&](const Eigen::Vector3d& p_W) -> const ObjectClearance* {
    const ClearanceMonitor::Sample sample = monitor.query(p_W, 0.0);
    if (sample.clearance_m && *sample.clearance_m <= 0.0) {
      return &monitor.clearances()[sample.nearest];
    }
    return nullptr;
  };
  const auto outside = [&](const Eigen::Vector3d& p_W) { return !sc.world.bounds.contains(p_W); };
  std::size_t first = 0, last = track_W.size();
  while (first < last && (blocker(track_W[first]) || outside(track_W[first]))) ++first;
  while (last > first && (blocker(track_W[last - 1]) || outside(track_W[last - 1]))) --last;
  if (last - first < 2) {
    std::ostringstream msg;
    msg << "no clear inspection pass beside line '" << line.name << "' at standoff "
        << sc.mission.standoff_m << " m and height_offset " << sc.mission.height_offset_m
        << " m: every point is outside the world bounds or within safety_radius + vehicle "
           "radius = "
        << inflation_m << " m of an object";
    keys.line.fail(msg.str());
  }
  // The first point is a grid planner's goal: its cell must be free (see landingApproach).
  const double goal_margin_m = sc.planner.type == PlannerType::kStraight
                                   ? 0.0
                                   : sc.planner.resolution_m * (0.5 + std::sqrt(3.0));
  const auto reachable = [&](const Eigen::Vector3d& p_W) {
    const ClearanceMonitor::Sample sample = monitor.query(p_W, 0.0);
    const bool above_ground =
        !sc.world.ground_height_m ||
        p_W.z() - *sc.world.ground_height_m >= inflation_m + 0.5 * sc.planner.resolution_m;
    return above_ground && (!sample.clearance_m || *sample.clearance_m >= goal_margin_m);
  };
  while (last - first > 2 && !reachable(track_W[first])) ++first;
  for (std::size_t k = first; k < last; ++k) {
    if (outside(track_W[k])) {
      keys.line.fail("the inspection pass beside line '" + line.name + "' leaves the " +
                     "world bounds at " + fmt(track_W[k]));
    }
    if (const ObjectClearance* near = blocker(track_W[k])) {
      keys.line.fail("the inspection pass beside line '" + line.name + "' runs within " +
                     "safety_radius of " + near->object_class + " '" + near->name + "' at " +
                     fmt(track_W[k]) + "; change standoff or " + "height_offset");
    }
  }
  return {track_W.begin() + static_cast<std::ptrdiff_t>(first),
          track_W.begin() + static_cast<std::ptrdiff_t>(last)};
}

// The flown sortie's pass (its spans' passes one after the other) cut into the pieces clear of
// everything by safety_radius and inside the bounds, each of at least two points. The planner
// flies round what lies between two pieces, and reaches their ends, which may lie nearer the
// line than its grid's cells, from the nearest free cell (planOnMap).
void stretchPieces(Scenario& sc, const MissionKeys& keys,
                   const ClearanceMonitor::Geometry& geometry) {
  const std::vector<Eigen::Vector3d> raw =
      sortiePass(sc.mission.stretch,
                 sc.mission.sorties.sorties[static_cast<std::size_t>(sc.mission.sortie - 1)]);
  const double inflation_m = planningInflation_m(sc);
  if (!keepClearPieces(sc, geometry, raw)) {
    std::ostringstream msg;
    msg << "no clear inspection pass beside the stretch at standoff " << sc.mission.standoff_m
        << " m and height_offset " << sc.mission.height_offset_m
        << " m: every point is outside the world bounds or within safety_radius + vehicle radius = "
        << inflation_m << " m of an object";
    keys.circuit.fail(msg.str());
  }
}

// The landing column: from the touchdown point (the vehicle resting on the pad's centre) up
// to approach_height, every point must be clear of everything but the pad and the ground by
// safety_radius. Scans in steps far finer than any inflated obstacle (at least 2 x the vehicle
// radius thick), so none is stepped over.
Eigen::Vector3d landingApproach(const Scenario& sc, const MissionKeys& keys,
                                const ClearanceMonitor::Geometry& geometry) {
  const LandingPad& pad = *sc.world.findPad(sc.mission.pad);
  const double radius_m = sc.vehicle.collision_radius_m;
  const Eigen::Vector3d touchdown_W = pad.position_W + Eigen::Vector3d(0.0, 0.0, radius_m);
  const Eigen::Vector3d wanted_W =
      pad.position_W + Eigen::Vector3d(0.0, 0.0, sc.mission.approach_height_m);
  if (wanted_W.z() <= touchdown_W.z() + 0.1) {
    keys.approach_height.fail(
        "the approach point must be at least 0.1 m above the touchdown height: the vehicle "
        "rests on the pad with its centre collision_radius = " +
        std::to_string(radius_m) + " m above it");
  }
  if (!sc.world.bounds.contains(wanted_W)) {
    (keys.approach_height_given ? keys.approach_height : keys.pad)
        .fail("the approach point " + fmt(wanted_W) + " above pad '" + pad.name +
              "' is outside the world bounds");
  }
  const double inflation_m = planningInflation_m(sc);
  ClearanceMonitor monitor(geometry, inflation_m);
  monitor.setIgnored(pad.name);
  if (sc.world.ground_height_m) monitor.setIgnored("ground");
  // The approach point is a planner's goal: the grid cell holding it must be free, and a grid
  // blocks a cell up to resolution / 2 beyond the inflation, measured from cell centres up to
  // sqrt(3) / 2 resolution off the geometry and the point.
  const double cell_m = sc.planner.type == PlannerType::kStraight ? 0.0 : sc.planner.resolution_m;
  const double goal_margin_m = cell_m * (0.5 + std::sqrt(3.0));
  const double step_m = 0.02;
  const int steps = static_cast<int>(std::ceil((wanted_W.z() - touchdown_W.z()) / step_m));
  // Reachable: clear of everything but the ground (the pad too: the planner avoids it) by
  // the margin, and of the ground by the grid's own rule plus the goal cell's offset.
  ClearanceMonitor reach(geometry, inflation_m);
  if (sc.world.ground_height_m) reach.setIgnored("ground");
  const auto reachable = [&](const Eigen::Vector3d& p_W) {
    const ClearanceMonitor::Sample sample = reach.query(p_W, 0.0);
    const bool above_ground = !sc.world.ground_height_m ||
                              p_W.z() - *sc.world.ground_height_m >= inflation_m + 0.5 * cell_m;
    return above_ground && (!sample.clearance_m || *sample.clearance_m >= goal_margin_m);
  };
  std::optional<Eigen::Vector3d> approach_W;  // the highest reachable point of the column
  Eigen::Vector3d last_free_W = touchdown_W;
  for (int k = 0; k <= steps; ++k) {
    Eigen::Vector3d p_W = touchdown_W;
    p_W.z() = std::min(wanted_W.z(), touchdown_W.z() + k * step_m);
    const ClearanceMonitor::Sample sample = monitor.query(p_W, 0.0);
    if (sample.clearance_m && *sample.clearance_m <= 0.0) {
      if (k == 0) {
        const ObjectClearance& near = monitor.clearances()[sample.nearest];
        keys.pad.fail("pad '" + pad.name + "' cannot be landed on: resting on it, the " +
                      "vehicle would be within safety_radius (" +
                      std::to_string(sc.planner.safety_radius_m) + " m) of " + near.object_class +
                      " '" + near.name + "'");
      }
      break;
    }
    last_free_W = p_W;
    if (reachable(p_W)) approach_W = p_W;
  }
  // Without a reachable point the planner reports the blocked goal itself.
  return approach_W.value_or(last_free_W);
}

}  // namespace

void resolveMissionGeometry(Scenario& sc, const MissionKeys& keys,
                            const ClearanceMonitor::Geometry& geometry) {
  checkClearOfObstacles(sc, keys, geometry);
  if (sc.mission.type == MissionType::kLand) {
    sc.mission.approach_W = landingApproach(sc, keys, geometry);
  }
  if (sc.mission.type == MissionType::kInspectLine && sc.mission.stretch.empty()) {
    sc.mission.track_W = inspectionTrack(sc, keys, geometry);
    sc.mission.track_pieces = {{0, sc.mission.track_W.size()}};
    sc.mission.goal_W = sc.mission.track_W.back();
  } else if (sc.mission.type == MissionType::kInspectLine) {
    stretchPieces(sc, keys, geometry);
  } else if (sc.mission.type == MissionType::kInspectTower) {
    resolveTowerPattern(sc, keys, geometry);
  }
}

void resolveMissionGeometry(Scenario& sc, const MissionKeys& keys) {
  const ClearanceMonitor::Geometry geometry(sc.world);
  resolveMissionGeometry(sc, keys, geometry);
}

Scenario loadMission(const std::string& path, const std::vector<Override>& overrides,
                     const LoadOptions& options) {
  const ScenarioDocument document(path, overrides, options);
  Scenario sc = document.base();
  resolveMissionGeometry(sc, document.missionKeys());
  return sc;
}

CompiledMission compileMission(const std::string& path, const std::vector<Override>& overrides,
                               const LoadOptions& options) {
  const ScenarioDocument document(path, overrides, options);
  return compileMission(document.base(), document.missionKeys());
}

CompiledMission compileMission(Scenario scenario, const MissionKeys& keys) {
  CompiledMission m{std::move(scenario), nullptr};
  m.world = std::make_shared<const WorldModel>(m.scenario.world);
  resolveMissionGeometry(m.scenario, keys, m.world->clearance());
  return m;
}

}  // namespace uavsim::sim
