#include "sim/mission/mission_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "planning/fastest_smoothing.h"
#include "planning/line_of_sight.h"
#include "planning/planner_factory.h"
#include "sim/base/random_streams.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/mission/tower_pattern.h"
#include "sim/mission/world_grid.h"
#include "sim/sampling/exact_motion.h"
#include "sim/sampling/sampling_planner.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/patrol_laps.h"

namespace uavsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double polylineLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

// Samples of the curve for plan.json: each span's ends and three points between.
std::vector<Eigen::Vector3d> sampleCurve(const planning::UniformCubicBspline& c) {
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < c.spanCount(); ++k) {
    for (int i = 0; i < 4; ++i) out.push_back(c.evaluateSpan(k, i / 4.0));
  }
  out.push_back(c.evaluate(c.spanCount()));
  return out;
}

// A stretch's pass without the stations it does not need: Douglas and Peucker's simplification
// (every dropped point within kPassTolerance_m of the polyline kept). The stations are a metre
// apart along a sagging line; as corners of the path each would be rounded in a few centimetres,
// which the reference flies slowly.
constexpr double kPassTolerance_m = 0.1;                         // chosen, not measured
constexpr double kMaxRoundedTurn_rad = 0.5 * 3.141592653589793;  // chosen: sharper turns stop
std::vector<Eigen::Vector3d> simplifyPass(std::vector<Eigen::Vector3d>::const_iterator begin,
                                          std::vector<Eigen::Vector3d>::const_iterator end) {
  const std::vector<Eigen::Vector3d> in(begin, end);
  std::vector<bool> keep(in.size(), false);
  keep.front() = keep.back() = true;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, in.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const Eigen::Vector3d ab = in[b] - in[a];
    double worst_m = 0.0;
    std::size_t worst = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double t = ab.squaredNorm() > 0
                           ? std::clamp((in[i] - in[a]).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                           : 0.0;
      const double d_m = (in[a] + t * ab - in[i]).norm();
      if (d_m > worst_m) worst_m = d_m, worst = i;
    }
    if (worst_m <= kPassTolerance_m) continue;
    keep[worst] = true;
    todo.emplace_back(a, worst);
    todo.emplace_back(worst, b);
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (keep[i]) out.push_back(in[i]);
  }
  return out;
}

planning::BsplineTrajectoryOptions referenceOptions(const Scenario& s, double initial_yaw_rad,
                                                    double max_speed_mps) {
  planning::BsplineTrajectoryOptions o;
  o.limits = {max_speed_mps, s.trajectory.max_accel_mps2, s.trajectory.max_jerk_mps3};
  o.initial_yaw_rad = initial_yaw_rad;
  return o;
}

// Index ranges [begin, end) of a plan's path_W.
using PathRuns = std::vector<std::pair<std::size_t, std::size_t>>;

// The control points of the reference through path_W whose `runs` (inspect_tower's pieces: points
// about a metre apart along a curve of continuous curvature) are the curve's own control points,
// each run from rest to rest, and whose legs between them are smoothed as any path is. The corner
// smoother would round each of a run's points on its own, within 0.45 of a metre, and the
// curvature it leaves rises and falls at every point: the reference would crawl round the whole
// pattern (inspect_tower's turns at 0.93 m/s where 2 were asked).
std::vector<Eigen::Vector3d> runControlPoints(const Scenario& s,
                                              const planning::DistanceField& clearance,
                                              const planning::BsplineTrajectoryOptions& options,
                                              bool may_blend_initial_yaw, const MissionPlan& plan,
                                              const PathRuns& runs) {
  const std::vector<Eigen::Vector3d>& path_W = plan.path_W;
  std::vector<Eigen::Vector3d> points;
  // A clamped sequence after another: both are at rest on the same point, kept three times once.
  const auto append = [&](const std::vector<Eigen::Vector3d>& clamped) {
    points.insert(points.end(), clamped.begin() + (points.empty() ? 0 : 3), clamped.end());
  };
  const auto leg = [&](std::size_t from, std::size_t to) {  // path_W[from..to], to included
    const std::vector<Eigen::Vector3d> polyline(
        path_W.begin() + static_cast<std::ptrdiff_t>(from),
        path_W.begin() + static_cast<std::ptrdiff_t>(to) + 1);
    if (polylineLength(polyline) < 1e-9) return;
    planning::PathSmootherOptions smoother;
    if (!s.mission.stretch.empty()) smoother.max_rounded_turn_rad = kMaxRoundedTurn_rad;
    planning::BsplineTrajectoryOptions leg_options = options;
    if (from > 0) leg_options.initial_yaw_rad.reset();  // a leg after a run starts at rest
    append(planning::fastestSmoothing(polyline, clearance, leg_options, smoother,
                                      from == 0 && may_blend_initial_yaw)
               .path.curve.controlPoints());
  };
  std::size_t at = 0;
  for (const auto& [begin, end] : runs) {
    leg(at, begin);
    append(pieceControlPoints({path_W.begin() + static_cast<std::ptrdiff_t>(begin),
                               path_W.begin() + static_cast<std::ptrdiff_t>(end)},
                              options.limits));
    at = end - 1;
  }
  leg(at, path_W.size() - 1);
  return points;
}

// The reference of a found plan, and the length it flies.
void buildReference(const Scenario& s, const planning::DistanceField* clearance,
                    double initial_yaw_rad, bool may_blend_initial_yaw, double max_speed_mps,
                    MissionPlan& plan, const PathRuns& runs = {}) {
  const planning::SpeedLimits limits{max_speed_mps, s.trajectory.max_accel_mps2,
                                     s.trajectory.max_jerk_mps3};
  if (s.trajectory.smoothing == Smoothing::kNone) {
    plan.reference.emplace<planning::PolylineTrajectory>(plan.path_W, limits, initial_yaw_rad);
    plan.path_length_m = polylineLength(plan.path_W);
    return;
  }
  if (clearance == nullptr) {
    const auto& reference = plan.reference.emplace<planning::BsplineTrajectory>(
        planning::UniformCubicBspline::clamped(plan.path_W),
        referenceOptions(s, initial_yaw_rad, max_speed_mps));
    plan.smoothed_W = sampleCurve(reference.curve());
    plan.path_length_m = reference.length_m();
    return;
  }
  if (!runs.empty()) {
    const auto& reference = plan.reference.emplace<planning::BsplineTrajectory>(
        planning::UniformCubicBspline(
            runControlPoints(s, *clearance, referenceOptions(s, initial_yaw_rad, max_speed_mps),
                             may_blend_initial_yaw, plan, runs)),
        referenceOptions(s, initial_yaw_rad, max_speed_mps));
    plan.smoothed_W = sampleCurve(reference.curve());
    plan.path_length_m = reference.length_m();
    return;
  }
  // Sharp corners become stops where a curve would be crawled (planning/fastest_smoothing.h).
  planning::PathSmootherOptions options;
  // A stretch turns back at the ends of its pass: stopped and turned rather than crawled round.
  if (!s.mission.stretch.empty()) options.max_rounded_turn_rad = kMaxRoundedTurn_rad;
  planning::FastestSmoothing smoothed = planning::fastestSmoothing(
      plan.path_W, *clearance, referenceOptions(s, initial_yaw_rad, max_speed_mps), options,
      may_blend_initial_yaw);
  plan.smoothed_W = sampleCurve(smoothed.reference.curve());
  plan.path_length_m = smoothed.reference.length_m();
  plan.reference.emplace<planning::BsplineTrajectory>(std::move(smoothed.reference));
  plan.smoothing = std::move(smoothed.path);
}

// Where the vehicle's sphere on the reference first meets the exact geometry, in words, or
// empty. The reference is sampled every 10 ms (chords of at most max_speed x 10 ms, whose
// distance from the curve is below a micrometre at the accelerations flown), and no sample is
// queried within the clearance found at the last one queried: none there can be blocked.
std::string referenceContact(const planning::Trajectory& reference,
                             const ClearanceMonitor::Geometry& geometry, double radius_m) {
  constexpr double kStep_s = 0.01;
  ClearanceMonitor monitor(geometry, radius_m);
  const int samples = static_cast<int>(std::ceil(reference.duration_s() / kStep_s)) + 1;
  Eigen::Vector3d last_W = reference.sample(0.0).p_W;
  double free_m = -1.0;  // arc length still inside the last clearance
  for (int k = 0; k < samples; ++k) {
    const Eigen::Vector3d p_W = reference.sample(std::min(k * kStep_s, reference.duration_s())).p_W;
    free_m -= (p_W - last_W).norm();
    last_W = p_W;
    if (free_m > 0.0) continue;
    const ClearanceMonitor::Sample c = monitor.query(p_W, k * kStep_s);
    if (!c.clearance_m) return "";  // nothing to meet
    if (*c.clearance_m < 0.0) {
      const ObjectClearance& entry = monitor.clearances()[static_cast<std::size_t>(c.nearest)];
      std::ostringstream m;
      m << "its path meets '" << entry.name << "' at (" << p_W.x() << ", " << p_W.y() << ", "
        << p_W.z() << "), " << k * kStep_s << " s into the reference";
      return m.str();
    }
    free_m = *c.clearance_m;
  }
  return "";
}

// A waypoint flown through lies within this share of its tolerance of the joined curve (the
// rest is the vehicle's tracking error, millimetres at these speeds: docs/vehicle.md).
constexpr double kPassOffsetShare = 0.8;  // chosen, not measured
// At most this many legs are joined into one curve (its cost grows with them); the last of them
// then stops.
constexpr std::size_t kMaxJoinedLegs = 200;  // chosen
// Below this the reference passing a waypoint has stopped there (a kink of the smoother: a
// corner it could not round clear of obstacles).
constexpr double kStoppedSpeed_mps = 1e-3;

// The curve parameter nearest to point `vertex` of the polyline smoothed into `path`: a corner's
// apex (planning/path_smoother.h), else searched between the apexes of the corners around it.
double nearestParameter(const planning::SmoothedPath& path, std::size_t vertex,
                        const Eigen::Vector3d& p_W) {
  const std::vector<std::size_t>& corners = path.corner_vertex;
  const auto it = std::lower_bound(corners.begin(), corners.end(), vertex);
  const auto i = static_cast<double>(it - corners.begin());
  if (it != corners.end() && *it == vertex) return 5.0 * i + 4.0;
  const double lo = it == corners.begin() ? 0.0 : 5.0 * (i - 1.0) + 4.0;
  const double hi = it == corners.end() ? path.curve.spanCount() : 5.0 * i + 4.0;
  const auto distance = [&](double u) { return (path.curve.evaluate(u) - p_W).norm(); };
  constexpr int kPerSpan = 64;
  const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) * kPerSpan)));
  double best_u = lo;
  for (int k = 1; k <= n; ++k) {
    const double u = lo + (hi - lo) * k / n;
    if (distance(u) < distance(best_u)) best_u = u;
  }
  // Then by ternary search within a sample of it (the distance is unimodal that near).
  double a = std::max(lo, best_u - (hi - lo) / n), b = std::min(hi, best_u + (hi - lo) / n);
  for (int k = 0; k < 60; ++k) {
    const double m1 = a + (b - a) / 3.0, m2 = b - (b - a) / 3.0;
    if (distance(m1) < distance(m2)) {
      b = m2;
    } else {
      a = m1;
    }
  }
  return 0.5 * (a + b);
}

// A waypoints or patrol mission's legs joined where they pass through a waypoint: one reference
// leg per run of legs between stops, and for each route leg its run and, passed through, the
// parameter of its run's curve nearest its target.
struct JoinedRoute {
  std::vector<planning::LegSequenceTrajectory::Leg> legs;
  std::vector<std::size_t> run_of;
  std::vector<std::optional<double>> u;
  bool any = false;  // some run joined
};

// Each run of legs that ends at a stop (a dwell, a yaw, the last leg) and passes through the
// waypoints between: their shortcut paths joined into one polyline and smoothed as one
// (fastestSmoothing), each corner at a waypoint rounded within kPassOffsetShare of its
// tolerance, each leg's stretches at its own speed_mps; kept when the curve passes each waypoint
// within that, comes no nearer obstacles than the legs' own curves did (less the smoother's
// tolerance) and does not meet the exact geometry; else the run is flown leg by leg, stopping at
// each waypoint, and `stop` says why. `legs` and `route` are the legs planned one by one;
// `leg_clearance_m` their curves' clearance.
JoinedRoute joinPassThroughs(const Scenario& s, const WorldModel& world,
                             const planning::DistanceField& field, double start_yaw_rad,
                             const std::vector<planning::LegSequenceTrajectory::Leg>& legs,
                             const std::vector<double>& leg_clearance_m,
                             std::vector<RouteLeg>& route) {
  JoinedRoute out;
  out.run_of.resize(route.size());
  out.u.resize(route.size());
  const auto endYaw = [](const planning::LegSequenceTrajectory::Leg& leg) {
    return leg.hold_yaw_rad ? *leg.hold_yaw_rad : leg.path->sample(leg.path->duration_s()).yaw_rad;
  };
  const auto passes = [&](std::size_t k) {
    return k + 1 < route.size() && route[k].dwell_s == 0.0 && !legs[k].hold_yaw_rad;
  };
  const auto keep = [&](std::size_t k) {
    out.run_of[k] = out.legs.size();
    out.legs.push_back(legs[k]);
  };
  const double res = field.geometry().resolution_m();
  for (std::size_t a = 0; a < route.size();) {
    std::size_t b = a;
    while (passes(b) && b - a + 1 < kMaxJoinedLegs) ++b;
    if (passes(b)) route[b].stop = "the legs flown through in one run reached their limit";
    if (b == a) {
      keep(a);
      ++a;
      continue;
    }
    std::vector<Eigen::Vector3d> polyline_W;
    std::vector<double> offset_m;
    std::vector<std::size_t> junction;  // polyline index of each waypoint passed
    double clearance_m = std::numeric_limits<double>::infinity();
    for (std::size_t k = a; k <= b; ++k) {
      const std::vector<Eigen::Vector3d>& path_W = route[k].path_W;
      polyline_W.insert(polyline_W.end(), path_W.begin() + (k == a ? 0 : 1), path_W.end());
      offset_m.resize(polyline_W.size(), std::numeric_limits<double>::infinity());
      if (k < b) {
        junction.push_back(polyline_W.size() - 1);
        offset_m.back() = kPassOffsetShare * route[k].tolerance_m;
      }
      clearance_m = std::min(clearance_m, leg_clearance_m[k]);
    }
    planning::PathSmootherOptions smoother;
    smoother.max_offset_m = offset_m;
    planning::BsplineTrajectoryOptions options = referenceOptions(
        s, out.legs.empty() ? start_yaw_rad : endYaw(out.legs.back()), s.trajectory.max_speed_mps);
    options.even_yaw_on_curves = true;
    // Each leg's speed over the curve from the waypoint before it to its own (the corners
    // are the same whatever fastestSmoothing makes a kink, so are these parameters).
    const planning::SmoothedPath first = planning::smoothPath(polyline_W, field, smoother);
    std::vector<double> u_at(junction.size());
    for (std::size_t j = 0; j < junction.size(); ++j) {
      u_at[j] = nearestParameter(first, junction[j], polyline_W[junction[j]]);
    }
    for (std::size_t k = a; k <= b; ++k) {
      const std::optional<std::size_t> w = route[k].waypoint;
      const std::optional<double> speed = w ? s.mission.waypoints[*w].speed_mps : std::nullopt;
      if (!speed || *speed >= s.trajectory.max_speed_mps) continue;
      options.speed_caps.push_back(
          {k == a ? 0.0 : u_at[k - a - 1], k == b ? first.curve.spanCount() : u_at[k - a], *speed});
    }
    planning::FastestSmoothing joined =
        planning::fastestSmoothing(polyline_W, field, options, smoother);
    std::string why;
    for (std::size_t j = 0; j < junction.size() && why.empty(); ++j) {
      u_at[j] = nearestParameter(joined.path, junction[j], polyline_W[junction[j]]);
      const double d_m = (joined.path.curve.evaluate(u_at[j]) - polyline_W[junction[j]]).norm();
      if (d_m > kPassOffsetShare * route[a + j].tolerance_m + 1e-9) {
        std::ostringstream m;
        m << "the joined curve passes leg " << a + j + 1 << "'s waypoint " << d_m << " m off";
        why = m.str();
      }
    }
    const double required_m = clearance_m - smoother.clearance_tolerance_cells * res;
    if (why.empty() && joined.path.curve_clearance_m < required_m) {
      std::ostringstream m;
      m << "the joined curve comes " << joined.path.curve_clearance_m
        << " m from obstacles, nearer than the legs' " << clearance_m << " m";
      why = m.str();
    }
    if (why.empty()) {
      why =
          referenceContact(joined.reference, world.knownClearance(), s.vehicle.collision_radius_m);
      if (!why.empty()) why = "the joined curve: " + why;
    }
    if (!why.empty()) {
      for (std::size_t k = a; k <= b; ++k) {
        if (k < b) route[k].stop = why;
        keep(k);
      }
      a = b + 1;
      continue;
    }
    for (std::size_t k = a; k <= b; ++k) {
      out.run_of[k] = out.legs.size();
      if (k < b) out.u[k] = u_at[k - a];
    }
    out.legs.push_back(
        {std::make_shared<const planning::BsplineTrajectory>(std::move(joined.reference)),
         legs[b].hold_s, legs[b].hold_yaw_rad});
    out.any = true;
    a = b + 1;
  }
  return out;
}

}  // namespace

const planning::Trajectory& MissionPlan::trajectory() const {
  if (const auto* p = std::get_if<planning::PolylineTrajectory>(&reference)) return *p;
  if (const auto* b = std::get_if<planning::BsplineTrajectory>(&reference)) return *b;
  if (const auto* l = std::get_if<planning::LegSequenceTrajectory>(&reference)) return *l;
  throw std::logic_error("MissionPlan::trajectory: the plan has no reference (no path found)");
}

Eigen::Vector3d missionGoal(const Scenario& s) {
  switch (s.mission.type) {
    case MissionType::kLand:
      return s.mission.approach_W;
    case MissionType::kInspectLine:
    case MissionType::kInspectTower:
      return s.mission.track_W.empty() ? s.mission.goal_W : s.mission.track_W.front();
    case MissionType::kGoto:
    case MissionType::kWaypoints:
    case MissionType::kPatrol:
      break;
  }
  return s.mission.goal_W;
}

std::optional<Eigen::Vector3d> nearestEscape(
    const planning::GridGeometry& g, const Eigen::Vector3d& p_W,
    const std::function<bool(const Eigen::Vector3i&)>& free, const Eigen::Vector3d& toward) {
  const Eigen::Vector3i c = g.cellOf(p_W);
  // Cells behind `toward` count as farther by the whole escape distance.
  const double behind_m2 = 4.0 * kEscapeCells * kEscapeCells * g.resolution_m() * g.resolution_m();
  std::vector<std::pair<double, Eigen::Vector3i>> candidates;
  for (int k = -kEscapeCells; k <= kEscapeCells; ++k) {
    for (int j = -kEscapeCells; j <= kEscapeCells; ++j) {
      for (int i = -kEscapeCells; i <= kEscapeCells; ++i) {
        const Eigen::Vector3i n = c + Eigen::Vector3i(i, j, k);
        if (!g.contains(n)) continue;
        const Eigen::Vector3d d_W = g.cellCenter_W(n) - p_W;
        candidates.emplace_back(d_W.squaredNorm() + (d_W.dot(toward) < 0.0 ? behind_m2 : 0.0), n);
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [d2, n] : candidates) {
    if (free(n)) return g.cellCenter_W(n);
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> nearestFree(const planning::OccupancyGrid& blocked,
                                           const Eigen::Vector3d& p_W,
                                           const Eigen::Vector3d& toward) {
  const planning::GridGeometry& g = blocked.geometry();
  const Eigen::Vector3i c = g.cellOf(p_W);
  if (!g.contains(c) || !blocked.occupied(c)) return std::nullopt;
  return nearestEscape(
      g, p_W, [&](const Eigen::Vector3i& n) { return !blocked.occupied(n); }, toward);
}

std::optional<Eigen::Vector3d> nearestFree(const planning::BrickGrid& blocked,
                                           const Eigen::Vector3d& p_W,
                                           const Eigen::Vector3d& toward) {
  const planning::GridGeometry& g = blocked.geometry();
  const Eigen::Vector3i c = g.cellOf(p_W);
  if (!g.contains(c) || !blocked.isBlocked(c)) return std::nullopt;
  return nearestEscape(
      g, p_W, [&](const Eigen::Vector3i& n) { return !blocked.isBlocked(n); }, toward);
}

// A waypoints or patrol mission: each leg planned on the shared map from the previous target,
// where the vehicle rests facing the yaw it arrived or turned to, smoothed on its own and checked
// against the exact geometry, then flown in turn (LegSequenceTrajectory). A patrol's laps fly the
// same legs from the second lap on: each distinct leg (ends and start yaw) is planned once.
MissionPlan planRoute(const Scenario& s, const WorldModel& world, const PlanningMap& map) {
  const Mission& m = s.mission;
  struct Target {
    std::optional<std::size_t> waypoint;
    int lap;
  };
  MissionPlan out;
  out.status = planning::PlannerStatus::kFound;
  if (map.blocked || map.bricks) {
    out.grid = map.blocked ? map.blocked->geometry() : map.bricks->geometry();
  }
  out.grid_ms = map.prepare_ms;
  struct Planned {
    std::size_t from_key;  // previous target (waypoint index, or n: the start)
    std::size_t to_key;
    double yaw_rad;
    std::shared_ptr<const planning::Trajectory> reference;
    std::vector<Eigen::Vector3d> path_W;
    double curve_clearance_m;  // its smoothed curve's (infinite without smoothing)
  };
  std::vector<Planned> planned;
  std::vector<double> leg_clearance_m;
  std::vector<planning::LegSequenceTrajectory::Leg> legs;
  const std::size_t n = m.waypoints.size();
  const std::size_t home = n;  // the key of mission.start
  std::size_t from = home;
  double yaw_rad = m.initial.rpy_rad.z();
  int leg_number = 0;
  // Plans (or reuses) the leg from `from` to `to`; false when no path.
  const auto addLeg = [&](std::size_t to, const Target& target) {
    const Eigen::Vector3d from_W = from == home ? m.start_W : m.waypoints[from].p_W;
    const Eigen::Vector3d to_W = to == home ? m.start_W : m.waypoints[to].p_W;
    const Waypoint* w = to == home ? nullptr : &m.waypoints[to];
    auto it = std::find_if(planned.begin(), planned.end(), [&](const Planned& p) {
      return p.from_key == from && p.to_key == to && p.yaw_rad == yaw_rad;
    });
    if (it == planned.end()) {
      PlanStart start;
      start.p_W = from_W;
      start.yaw_rad = yaw_rad;
      start.goal_W = to_W;
      const std::string stream = leg_number == 0 ? std::string(streams::kPlanner)
                                                 : std::string(streams::kPlanner) +
                                                       std::string(streams::kLegSuffix) +
                                                       std::to_string(leg_number);
      start.stream = stream;
      if (w) start.max_speed_mps = w->speed_mps;
      MissionPlan leg = planOnMap(s, map, start);
      ++leg_number;
      out.planner = leg.planner;
      out.time_ms += leg.time_ms;
      if (leg.nodes_expanded)
        out.nodes_expanded = out.nodes_expanded.value_or(0) + *leg.nodes_expanded;
      if (!leg.found()) {
        out.status = leg.status;
        return false;
      }
      if (s.planner.type != PlannerType::kStraight) {
        const std::string contact = referenceContact(leg.trajectory(), world.knownClearance(),
                                                     s.vehicle.collision_radius_m);
        if (!contact.empty()) {
          out.status = planning::PlannerStatus::kNoPath;
          out.collision_detail = "leg " + std::to_string(legs.size() + 1) + ": " + contact;
          return false;
        }
      }
      std::shared_ptr<const planning::Trajectory> reference;
      if (auto* b = std::get_if<planning::BsplineTrajectory>(&leg.reference)) {
        reference = std::make_shared<const planning::BsplineTrajectory>(std::move(*b));
      } else {
        reference = std::make_shared<const planning::PolylineTrajectory>(
            std::move(std::get<planning::PolylineTrajectory>(leg.reference)));
      }
      out.grid_path_W.insert(out.grid_path_W.end(), leg.grid_path_W.begin(), leg.grid_path_W.end());
      out.smoothed_W.insert(out.smoothed_W.end(), leg.smoothed_W.begin(), leg.smoothed_W.end());
      planned.push_back({from, to, yaw_rad, std::move(reference), std::move(leg.path_W),
                         leg.smoothing ? leg.smoothing->curve_clearance_m
                                       : std::numeric_limits<double>::infinity()});
      it = planned.end() - 1;
    }
    planning::LegSequenceTrajectory::Leg leg{it->reference, w ? w->dwell_s : 0.0,
                                             w ? w->yaw_rad : std::nullopt};
    legs.push_back(leg);
    leg_clearance_m.push_back(it->curve_clearance_m);
    RouteLeg r;
    r.waypoint = target.waypoint;
    r.lap = target.lap;
    r.target_W = to_W;
    r.tolerance_m = w ? w->tolerance_m : s.success.goal_tolerance_m;
    r.dwell_s = w ? w->dwell_s : 0.0;
    r.path_W = it->path_W;
    out.path_W.insert(out.path_W.end(), r.path_W.begin() + (out.path_W.empty() ? 0 : 1),
                      r.path_W.end());
    out.legs.push_back(std::move(r));
    yaw_rad = leg.hold_yaw_rad ? *leg.hold_yaw_rad
                               : it->reference->sample(it->reference->duration_s()).yaw_rad;
    from = to;
    return true;
  };
  const auto lap = [&](int number) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!addLeg(i, {i, number})) return false;
    }
    return true;
  };
  if (!lap(1)) return out;
  if (m.type == MissionType::kPatrol) {
    int laps = m.repeat;
    if (m.until_reserve) {
      // Laps until the reference outlasts sim.max_time (the reserve ends it before), as many as
      // kMaxRouteLegs allows. Counted from a lap's least time, as a fixed repeat's: laps flown
      // through are faster than their legs planned one by one, and a count from those ended the
      // reference before sim.max_time with the pack above its reserve.
      const int most =
          static_cast<int>(InputLimits::kMaxRouteLegs / static_cast<std::int64_t>(n + 1));
      const std::optional<int> within =
          patrolLapsBeginningWithin(m, s.trajectory, s.sim.max_time_s, most);
      if (!lap(2)) return out;
      if (within) {
        laps = *within;
      } else {  // every waypoint within the tolerances of the next: the planned lap's time
        const planning::LegSequenceTrajectory two_laps(legs, {});
        const double lap_s = two_laps.departure_s(2 * n - 1) - two_laps.departure_s(n - 1);
        const double wanted = 2.0 + (lap_s > 0.0 ? std::ceil(s.sim.max_time_s / lap_s) : 0.0);
        laps = static_cast<int>(std::min(wanted, static_cast<double>(most)));
      }
      for (int k = 3; k <= laps; ++k) {
        if (!lap(k)) return out;
      }
    } else {
      laps = patrolLapsToPlan(m, s.trajectory, s.sim.max_time_s);
      for (int k = 2; k <= laps; ++k) {
        if (!lap(k)) return out;
      }
    }
    if (!addLeg(home, {std::nullopt, laps})) return out;
  }
  // Waypoints without a dwell or a yaw are flown through: the legs between stops joined into one
  // curve (on a smoothed grid plan: the smoother and its distance field).
  JoinedRoute joined;
  if (s.trajectory.smoothing == Smoothing::kBspline && map.distance != nullptr &&
      s.planner.type != PlannerType::kStraight) {
    joined = joinPassThroughs(s, world, *map.distance, m.initial.rpy_rad.z(), legs, leg_clearance_m,
                              out.legs);
  } else {
    joined.legs = legs;
    for (std::size_t k = 0; k < legs.size(); ++k) joined.run_of.push_back(k);
    joined.u.resize(legs.size());
  }
  if (joined.any) {
    // plan.json's curve: each reference leg's, once.
    out.smoothed_W.clear();
    std::vector<const planning::Trajectory*> seen;
    for (const planning::LegSequenceTrajectory::Leg& leg : joined.legs) {
      if (std::find(seen.begin(), seen.end(), leg.path.get()) != seen.end()) continue;
      seen.push_back(leg.path.get());
      if (const auto* b = dynamic_cast<const planning::BsplineTrajectory*>(leg.path.get())) {
        const std::vector<Eigen::Vector3d> curve_W = sampleCurve(b->curve());
        out.smoothed_W.insert(out.smoothed_W.end(), curve_W.begin(), curve_W.end());
      }
    }
  }
  std::vector<std::shared_ptr<const planning::Trajectory>> run_paths;
  for (const planning::LegSequenceTrajectory::Leg& leg : joined.legs) run_paths.push_back(leg.path);
  auto& reference = out.reference.emplace<planning::LegSequenceTrajectory>(
      std::move(joined.legs), planning::LegSequenceTrajectory::YawLimits{});
  for (std::size_t k = 0; k < out.legs.size(); ++k) {
    RouteLeg& r = out.legs[k];
    const std::size_t run = joined.run_of[k];
    if (!joined.u[k]) {
      r.arrival_s = reference.arrival_s(run);
      r.departure_s = reference.departure_s(run);
      continue;
    }
    // Passed through: at the curve's nearest point to it, gone where the reference leaves its
    // tolerance.
    const double run_start_s = run == 0 ? 0.0 : reference.departure_s(run - 1);
    const auto& curve = static_cast<const planning::BsplineTrajectory&>(*run_paths[run]);
    const double t_s = curve.timeAt_s(*joined.u[k]);
    r.arrival_s = run_start_s + t_s;
    const double speed_mps = curve.sample(t_s).v_W.norm();
    if (speed_mps > kStoppedSpeed_mps) {
      r.through_speed_mps = speed_mps;
    } else {
      r.stop = "the smoother stops there: no rounding of its corner keeps clear of obstacles";
    }
    constexpr double kStep_s = 0.01;
    double leave_s = t_s;
    while (leave_s < curve.duration_s() &&
           (curve.sample(leave_s).p_W - r.target_W).norm() <= r.tolerance_m) {
      leave_s += kStep_s;
    }
    r.departure_s = run_start_s + std::min(leave_s, curve.duration_s());
  }
  out.path_length_m = reference.length_m();
  return out;
}

MissionPlan planMission(const Scenario& s) { return planMission(s, WorldModel(s.world)); }

PlanningMap knownPlanningMap(const Scenario& s, const WorldModel& world,
                             std::optional<LazyWorldGrid>& lazy) {
  const bool sampling = isSamplingPlanner(s.planner.type);
  const double inflation_m = planningInflation_m(s);
  const auto t_grid = Clock::now();
  // The planner sees the known objects only (the others it can learn of by sensing them). The
  // sampling planners check the world's exact geometry, not the grid.
  const ClearanceMonitor::Geometry* geometry = sampling ? &world.knownClearance() : nullptr;
  // The grid is the world model's, built once; one that ignores obstacles needs none. A sampling
  // planner's path is smoothed against the grid's distance field like a grid planner's.
  // Jump point search and the sampling planners read the grid where they go (the search its
  // blocked cells, the smoother the distance field along the path): it is computed there, by
  // chunk. A* and the planners that read every cell get the whole grid at once.
  const WorldGrid* grid = nullptr;
  const bool jump_point = s.planner.type == planning::PlannerType::kAstar &&
                          s.planner.search == planning::GridSearch::kJumpPoint &&
                          s.planner.astar.connectivity == planning::Connectivity::k26;
  if (sampling || jump_point) {
    lazy.emplace(world.knownLazyGrid(s.planner.resolution_m, inflation_m));
  } else if (plannerInfo(s.planner.type).needs_grid) {
    grid = &world.knownGrid(s.planner.resolution_m, inflation_m);
  }
  PlanningMap map;
  if (grid) {
    map.blocked = &grid->blocked;
    map.distance = &grid->distance;
  } else if (lazy) {
    map.bricks = &lazy->blocked;
    map.distance = &lazy->distance;
  }
  map.geometry = geometry;
  map.prepare_ms = millisecondsSince(t_grid);
  return map;
}

MissionPlan planMission(const Scenario& s, const WorldModel& world) {
  std::optional<LazyWorldGrid> lazy;
  const PlanningMap map = knownPlanningMap(s, world, lazy);
  if (s.mission.type == MissionType::kWaypoints || s.mission.type == MissionType::kPatrol) {
    return planRoute(s, world, map);
  }
  PlanStart start;
  start.p_W = s.mission.start_W;
  start.yaw_rad = s.mission.initial.rpy_rad.z();  // the flight's start (level by default)
  MissionPlan plan = planOnMap(s, map, start);
  // Every planner checks a model of the world (a grid, sampled motions): what is flown is
  // checked against the exact geometry once more (the grid's, from the same objects).
  if (plan.found() && s.planner.type != PlannerType::kStraight) {
    plan.collision_detail =
        referenceContact(plan.trajectory(), world.knownClearance(), s.vehicle.collision_radius_m);
    if (!plan.collision_detail.empty()) {
      plan.status = planning::PlannerStatus::kNoPath;
      plan.reference = std::monostate{};
    }
  }
  return plan;
}

MissionPlan planOnMap(const Scenario& s, const PlanningMap& map, const PlanStart& start) {
  const bool sampling = isSamplingPlanner(s.planner.type);
  const double inflation_m = planningInflation_m(s);
  if (sampling && map.geometry == nullptr) {
    throw std::logic_error("planOnMap: a sampling planner needs the map's exact geometry");
  }
  // Jump point search on the grid computed where it goes; on a dense map (re-planning's online
  // map) A*, the same cost: JPS would first copy the map into its bricks at every re-plan, and
  // measured slower there (replan_forest: 17.3 ms a re-plan against A*'s 11.2).
  const planning::GridSearch search =
      map.bricks != nullptr ? s.planner.search : planning::GridSearch::kAStar;
  // Each planner type is built by the factory its row names (sim/scenario/planner_types.h).
  const std::unique_ptr<planning::Planner> planner =
      plannerInfo(s.planner.type).factory == planning::PlannerFactory::kSampling
          ? makeSamplingPlanner(s.planner.type, s.planner.ompl, *map.geometry, s.world.bounds,
                                inflation_m)
          : planning::makePlanner(s.planner.type, s.planner.astar, s.planner.apf_aco, search);
  MissionPlan plan;
  plan.planner = planner->name();
  const std::vector<Eigen::Vector3d>& track_W = s.mission.track_W;
  const bool pass = start.inspection_pass &&
                    (s.mission.type == MissionType::kInspectLine ||
                     s.mission.type == MissionType::kInspectTower) &&
                    start.pass_from < track_W.size();
  const Eigen::Vector3d start_W = start.p_W;
  const Eigen::Vector3d goal_W =
      start.goal_W.value_or(pass ? track_W[start.pass_from] : missionGoal(s));
  const bool has_grid = map.blocked != nullptr || map.bricks != nullptr;
  const bool gridded = has_grid && (planner->needsGrid() || sampling);
  if (gridded)
    plan.grid = map.blocked != nullptr ? map.blocked->geometry() : map.bricks->geometry();
  if ((planner->needsGrid() || sampling) && !gridded) {
    throw std::logic_error("planOnMap: the planner needs the map's grid");
  }
  // A stretch's pass runs nearer its line than a grid's cells may: a grid search reaches its
  // points from the nearest free cell on the leg's side, so that the path does not turn back
  // (the sampling planners check the exact geometry, which the pass's points are clear of).
  const bool snap = gridded && !sampling &&
                    (!s.mission.stretch.empty() || s.mission.type == MissionType::kInspectTower);
  const auto snapped = [&](const Eigen::Vector3d& p_W, const Eigen::Vector3d& toward) {
    if (!snap) return p_W;
    return (map.blocked != nullptr ? nearestFree(*map.blocked, p_W, toward)
                                   : nearestFree(*map.bricks, p_W, toward))
        .value_or(p_W);
  };
  // One leg from `from_W` (searched from `escape_W` when given) to `to_W`: its result, and in
  // path_W its shortcut path from the exact start to the exact goal.
  const auto solveLeg =
      [&](const Eigen::Vector3d& from_W, const std::optional<Eigen::Vector3d>& escape_W,
          const Eigen::Vector3d& to_W, std::uint64_t seed, std::vector<Eigen::Vector3d>& path_W) {
        const Eigen::Vector3d search_W = escape_W.value_or(from_W);
        const Eigen::Vector3d along_W = to_W - search_W;
        const Eigen::Vector3d search_from_W = snapped(search_W, along_W);
        const Eigen::Vector3d search_to_W = snapped(to_W, -along_W);
        const planning::PlanningProblem problem =
            !gridded ? planning::PlanningProblem::withoutGrid(from_W, to_W, seed)
            : map.blocked != nullptr
                ? planning::PlanningProblem(*map.blocked, search_from_W, search_to_W, seed)
                : planning::PlanningProblem(*map.bricks, search_from_W, search_to_W, seed);
        planning::PlannerResult r = planner->solve(problem, start.stop);
        if (r.status != planning::PlannerStatus::kFound) return r;
        if (sampling) {
          // The same line-of-sight shortcut as the grid planners', against the exact geometry.
          const ExactMotionChecker checker(*map.geometry, inflation_m, s.world.bounds,
                                           s.planner.ompl.motion_resolution_m);
          path_W = shortcutPath(checker, r.path_W);
          // A search from an escape point (re-planning from inside the inflation): the path still
          // starts where the vehicle is.
          if (escape_W) path_W.insert(path_W.begin(), from_W);
        } else if (gridded) {
          const std::vector<Eigen::Vector3i> shortcut =
              map.blocked != nullptr ? planning::shortcutPath(*map.blocked, r.path)
                                     : planning::shortcutPath(*map.bricks, r.path);
          // Fly from the exact start to the exact goal; where the search began or ended at a
          // nearer free cell than the end's own (a pass's point nearer a conductor than a cell's
          // width), by that cell's centre: the straight line from the end to the next corner is
          // not one the grid checked, and passed nearer the conductors attached to a tower than
          // safety_radius (0.25 m from one on a 1 m grid, 0.71 of 1.0 m on a 0.5 m grid).
          path_W = planning::cellCenters_W(*plan.grid, shortcut);
          if (search_from_W != search_W) {
            path_W.insert(path_W.begin(), from_W);
          } else {
            path_W.front() = from_W;
          }
          if (search_to_W != to_W) {
            path_W.push_back(to_W);
          } else {
            path_W.back() = to_W;
          }
          if (path_W.size() == 1) path_W.push_back(to_W);
        } else {
          path_W = r.path_W;
        }
        return r;
      };
  planning::PlannerResult r = solveLeg(start_W, start.search_from_W, goal_W,
                                       streamSeed(s.sim.seed, start.stream), plan.path_W);
  plan.status = r.status;
  if (gridded) plan.grid_ms = map.prepare_ms + r.setup_ms;
  plan.time_ms = r.time_ms;
  plan.nodes_expanded = r.nodes_expanded;
  plan.iterations = sampling ? r.iterations : r.best_iteration;
  plan.planner_seed = r.seed;
  plan.best_cost_per_iteration = std::move(r.best_cost_per_iteration);
  plan.cost_progress = std::move(r.cost_progress);
  plan.first_solution_ms = r.first_solution_ms;
  if (!plan.found()) return plan;
  plan.grid_path_W = sampling || gridded ? std::move(r.path_W) : std::vector<Eigen::Vector3d>{};
  PathRuns runs;  // inspect_tower's clear pieces in path_W
  if (pass) {
    // The pass from pass_from on: the rest of its piece, then each later piece, the planner
    // flying round what lies between two; a sortie then flies back to where it took off.
    int leg = 0;
    const auto flyTo = [&](const Eigen::Vector3d& to_W) {
      std::vector<Eigen::Vector3d> path_W;
      const Eigen::Vector3d from_W = plan.path_W.back();
      planning::PlannerResult lr = solveLeg(
          from_W, std::nullopt, to_W,
          streamSeed(s.sim.seed, std::string(start.stream) + std::string(streams::kLegSuffix) +
                                     std::to_string(++leg)),
          path_W);
      plan.time_ms += lr.time_ms;
      if (plan.nodes_expanded && lr.nodes_expanded) *plan.nodes_expanded += *lr.nodes_expanded;
      if (lr.status != planning::PlannerStatus::kFound) {
        plan.status = lr.status;
        return false;
      }
      if (sampling || gridded) {
        plan.grid_path_W.insert(plan.grid_path_W.end(), lr.path_W.begin(), lr.path_W.end());
      }
      plan.path_W.insert(plan.path_W.end(), path_W.begin() + 1, path_W.end());
      return true;
    };
    bool started = false;
    const PathRuns whole{{0, track_W.size()}};
    for (const auto& [begin, end] :
         s.mission.track_pieces.empty() ? whole : s.mission.track_pieces) {
      if (end <= start.pass_from) continue;
      const std::size_t first = std::max(begin, start.pass_from);
      if (started && !flyTo(track_W[first])) return plan;
      started = true;
      const auto piece_begin = track_W.begin() + static_cast<std::ptrdiff_t>(first);
      const auto piece_end = track_W.begin() + static_cast<std::ptrdiff_t>(end);
      if (s.mission.stretch.empty()) {
        const bool run =
            s.mission.type == MissionType::kInspectTower && piece_end - piece_begin >= 2;
        if (run) runs.emplace_back(plan.path_W.size() - 1, 0);
        plan.path_W.insert(plan.path_W.end(), piece_begin + 1, piece_end);
        if (run) runs.back().second = plan.path_W.size();
      } else {
        const std::vector<Eigen::Vector3d> piece = simplifyPass(piece_begin, piece_end);
        plan.path_W.insert(plan.path_W.end(), piece.begin() + 1, piece.end());
      }
    }
    if (s.mission.returns && !flyTo(s.mission.goal_W)) return plan;
  }
  buildReference(s, gridded ? map.distance : nullptr, start.yaw_rad, start.may_blend_initial_yaw,
                 std::min({s.trajectory.max_speed_mps,
                           start.max_speed_mps.value_or(s.trajectory.max_speed_mps),
                           s.mission.pattern_speed_mps.value_or(s.trajectory.max_speed_mps)}),
                 plan, runs);
  return plan;
}

}  // namespace uavsim::sim
