#include "sim/mission/tower_pattern.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <variant>

#include "planning/bspline.h"
#include "planning/bspline_trajectory.h"
#include "sim/mission/pass_pieces.h"
#include "sim/physics/vehicle_params.h"
#include "sim/scenario/sortie_plan.h"

namespace uavsim::sim {
namespace {

// The tower's surface as world triangles: a mesh's or voxel solid's own, a primitive's bounding
// box (its section is all the orbit needs).
std::vector<Eigen::Vector3d> towerTriangles_W(const WorldObject& tower) {
  const TriangleMesh* mesh = nullptr;
  if (const auto* m = std::get_if<MeshShape>(&tower.shape)) mesh = m->mesh.get();
  if (const auto* v = std::get_if<VoxelShape>(&tower.shape)) mesh = v->surface.get();
  std::vector<Eigen::Vector3d> corners_O;
  std::vector<Eigen::Vector3i> triangles;
  if (mesh != nullptr) {
    corners_O = mesh->vertices_m;
    triangles = mesh->triangles;
  } else {
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    if (const auto* b = std::get_if<BoxShape>(&tower.shape)) half = 0.5 * b->size_m;
    if (const auto* c = std::get_if<CylinderShape>(&tower.shape)) {
      half = {c->radius_m, c->radius_m, 0.5 * c->height_m};
    }
    if (const auto* s = std::get_if<SphereShape>(&tower.shape)) half.setConstant(s->radius_m);
    for (int i = 0; i < 8; ++i) {
      corners_O.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                             (i & 4 ? 1 : -1) * half.z());
    }
    // Two triangles joining the bottom and top faces' corners reach every height between.
    triangles = {{0, 3, 4}, {1, 2, 7}, {0, 1, 2}, {4, 5, 6}, {0, 5, 7}, {1, 6, 4}};
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(3 * triangles.size());
  for (const Eigen::Vector3i& t : triangles) {
    for (int k = 0; k < 3; ++k)
      out.push_back(tower.X_WO * corners_O[static_cast<std::size_t>(t[k])]);
  }
  return out;
}

// The box, in the horizontal frame Y (the tower's yaw, its origin), of the tower's surface
// between z0_m and z1_m: each triangle clipped to that slab (Sutherland-Hodgman).
Eigen::AlignedBox2d sectionBox_Y(const std::vector<Eigen::Vector3d>& triangles_W,
                                 const Eigen::Isometry3d& X_WY, double z0_m, double z1_m) {
  Eigen::AlignedBox2d box;
  const Eigen::Isometry3d X_YW = X_WY.inverse();
  std::vector<Eigen::Vector3d> poly, next;
  const auto clip = [&](double z, double sign) {
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector3d& a = poly[i];
      const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
      const double da = sign * (a.z() - z), db = sign * (b.z() - z);
      if (da >= 0.0) next.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) next.push_back(a + (b - a) * (da / (da - db)));
    }
    poly.swap(next);
  };
  for (std::size_t t = 0; t + 2 < triangles_W.size(); t += 3) {
    poly.assign(triangles_W.begin() + static_cast<std::ptrdiff_t>(t),
                triangles_W.begin() + static_cast<std::ptrdiff_t>(t + 3));
    clip(z0_m, 1.0);
    clip(z1_m, -1.0);
    for (const Eigen::Vector3d& p_W : poly) box.extend((X_YW * p_W).head<2>());
  }
  return box;
}

// The closed curve `offset_m` outside `box` (straight sides, quarter circles at the corners): its
// length, and its point at arc length s counter-clockwise from the middle of the right side (+x).
double orbitLength_m(const Eigen::AlignedBox2d& box, double offset_m) {
  return 2.0 * box.sizes().sum() + 2.0 * std::numbers::pi * offset_m;
}

Eigen::Vector2d orbitPoint(const Eigen::AlignedBox2d& box, double offset_m, double s) {
  const Eigen::Vector2d size = box.sizes(), lo = box.min(), hi = box.max();
  const double arc = 0.5 * std::numbers::pi * offset_m;
  const double pieces[8] = {0.5 * size.y(), arc, size.x(), arc, size.y(), arc, size.x(), arc};
  s = std::fmod(s, orbitLength_m(box, offset_m));
  if (s < 0.0) s += orbitLength_m(box, offset_m);
  const double cy = 0.5 * (lo.y() + hi.y());
  // Side or corner index and the distance into it.
  int k = 0;
  while (k < 7 && s > pieces[k]) s -= pieces[k++];
  const auto corner = [&](const Eigen::Vector2d& c, double start_rad) {
    const double a = start_rad + s / std::max(offset_m, 1e-9);
    return Eigen::Vector2d(c + offset_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
  };
  switch (k) {
    case 0:
      return {hi.x() + offset_m, cy + s};
    case 1:
      return corner({hi.x(), hi.y()}, 0.0);
    case 2:
      return {hi.x() - s, hi.y() + offset_m};
    case 3:
      return corner({lo.x(), hi.y()}, 0.5 * std::numbers::pi);
    case 4:
      return {lo.x() - offset_m, hi.y() - s};
    case 5:
      return corner({lo.x(), lo.y()}, std::numbers::pi);
    case 6:
      return {lo.x() + s, lo.y() - offset_m};
    default:
      break;
  }
  if (s <= pieces[7]) return corner({hi.x(), lo.y()}, 1.5 * std::numbers::pi);
  return {hi.x() + offset_m, lo.y() + (s - pieces[7])};  // back up the right side
}

// The arc length of the orbit's point at azimuth `from_rad` about the box's centre (the azimuth
// rises monotonically along the convex curve, from 0 at s = 0): bisected.
double orbitArcAt(const Eigen::AlignedBox2d& box, double offset_m, double from_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double goal = from_rad - two_pi * std::floor(from_rad / two_pi);
  const Eigen::Vector2d centre = box.center();
  double lo = 0.0, hi = orbitLength_m(box, offset_m);
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Eigen::Vector2d d = orbitPoint(box, offset_m, mid) - centre;
    double az = std::atan2(d.y(), d.x());
    if (az < 0.0) az += two_pi;
    (az < goal ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The box from a to b at w in [0, 1], eased (3 w^2 - 2 w^3) so that the orbit's radius changes
// with a continuous slope.
Eigen::AlignedBox2d blend(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b, double w) {
  const double e = w * w * (3.0 - 2.0 * w);
  return Eigen::AlignedBox2d(a.min() + e * (b.min() - a.min()), a.max() + e * (b.max() - a.max()));
}

constexpr double kDegToRad = std::numbers::pi / 180.0;

// A tower's pattern is refused beyond these (levels x triangles is the cost of its sections).
constexpr double kMaxTowerLevels = 2000;          // a 200 m tower at 0.1 m
constexpr double kMaxTowerPatternPoints = 2.0e6;  // 2000 km of orbits, days of flight

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

}  // namespace

double levelSpacing_m(const CameraParams& camera, double standoff_m) {
  const bool aims_at_unseen = camera.mount == CameraMount::kGimbal &&
                              (camera.gimbal.point_at == GimbalPointing::kMission ||
                               camera.gimbal.point_at == GimbalPointing::kNearestUnseen);
  return (aims_at_unseen ? 1.0 : 1.0 - TowerPattern::kOverlap) *
         footprint_m(camera, standoff_m).y();
}

double defaultTowerStandoff_m(const CameraParams& camera, const InspectionCriteria& criteria,
                              double inflation_m) {
  const double incidence_rad = std::clamp(criteria.max_incidence_deg, 1.0, 89.0) * kDegToRad;
  const double standoff_m =
      1e-3 * criteria.gsd_mm * camera.focal_px() * std::sin(2.0 * incidence_rad) / 4.0;
  return std::max(standoff_m, 2.0 * inflation_m);
}

double topViewHeight_m(double standoff_m, double max_incidence_deg) {
  const double tan_incidence = std::tan(std::clamp(max_incidence_deg, 1.0, 89.0) * kDegToRad);
  return standoff_m / tan_incidence;
}

TowerPattern planTowerPattern(const WorldObject& tower, double standoff_m,
                              const CameraParams& camera, double max_speed_mps,
                              const Eigen::Vector3d& start_W, double min_z_m,
                              double max_incidence_deg) {
  TowerPattern p;
  p.footprint_m = footprint_m(camera, standoff_m);
  p.level_spacing_m = levelSpacing_m(camera, standoff_m);
  p.speed_mps =
      std::min(max_speed_mps, (1.0 - TowerPattern::kOverlap) * p.footprint_m.x() * camera.rate_hz);
  p.frame_spacing_m = p.speed_mps / camera.rate_hz;

  // The tower's horizontal frame: its yaw about its origin.
  const Eigen::Vector3d x_W = tower.X_WO.linear().col(0);
  Eigen::Isometry3d X_WY = Eigen::Isometry3d::Identity();
  X_WY.linear() =
      Eigen::AngleAxisd(std::atan2(x_W.y(), x_W.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WY.translation() = tower.X_WO.translation();
  const Eigen::AlignedBox3d box_W = objectBox_W(tower);
  const double foot_z = std::max(box_W.min().z(), min_z_m - p.level_spacing_m);
  const double top_z = box_W.max().z();
  // Levels a spacing apart from half one above the foot to the first beyond the top's view
  // height, so that the top faces are seen from above; none below min_z. The first beyond:
  // (n - 1/2) spacings above the foot for the least n that passes it.
  const double view_z = top_z + topViewHeight_m(standoff_m, max_incidence_deg);
  const int n = static_cast<int>(std::floor((view_z - foot_z) / p.level_spacing_m + 0.5)) + 1;
  for (int k = 0; k < n; ++k) {
    const double z = foot_z + (k + 0.5) * p.level_spacing_m;
    if (z >= min_z_m) p.levels_z_m.push_back(z);
  }
  if (p.levels_z_m.empty()) p.levels_z_m.push_back(std::max(min_z_m, top_z));

  const std::vector<Eigen::Vector3d> triangles_W = towerTriangles_W(tower);
  const Eigen::Vector3d start_Y = X_WY.inverse() * start_W;
  const double from_rad = std::atan2(start_Y.y(), start_Y.x());
  // A level's section: the tower within half a spacing of it, and at least within the standoff
  // (so that nothing just above or below an orbit comes nearer than the standoff).
  const double band_m = std::max(0.5 * p.level_spacing_m, standoff_m);
  // A helix: each turn climbs from its level to the next one (the last turn is level), round
  // the section of the heights it spans. Where two turns meet, the orbit is round both sections
  // (the union of their boxes), eased into each turn's own over kBlend of it, so that the curve
  // and its curvature change gradually: the reference flies it at the pattern's speed, where a
  // step between sections would be a corner crawled round.
  const std::vector<double>& z = p.levels_z_m;
  std::vector<Eigen::AlignedBox2d> sections;
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double z0 = z[k], z1 = k + 1 < z.size() ? z[k + 1] : z[k];
    // A level more than the band above the top goes round the top's section.
    Eigen::AlignedBox2d section =
        sectionBox_Y(triangles_W, X_WY, std::min(z0, top_z) - band_m, z1 + band_m);
    if (section.isEmpty()) section = Eigen::AlignedBox2d(Eigen::Vector2d::Zero());
    sections.push_back(section);
  }
  constexpr double kStep_m = 1.0;
  constexpr double kBlend = 0.25;  // of a turn, at either end
  for (std::size_t k = 0; k < z.size(); ++k) {
    const double z0 = z[k], z1 = k + 1 < z.size() ? z[k + 1] : z[k];
    const Eigen::AlignedBox2d& own = sections[k];
    const Eigen::AlignedBox2d from = k > 0 ? own.merged(sections[k - 1]) : own;
    const Eigen::AlignedBox2d to = k + 1 < z.size() ? own.merged(sections[k + 1]) : own;
    const double longest_m = orbitLength_m(from.merged(to), standoff_m);
    const int n = std::max(8, static_cast<int>(std::ceil(longest_m / kStep_m)));
    for (int i = k > 0 ? 1 : 0; i <= n; ++i) {  // i = 0: where the previous turn ended
      const double w = static_cast<double>(i) / n;
      const Eigen::AlignedBox2d box = w < kBlend ? blend(from, own, w / kBlend)
                                      : w > 1.0 - kBlend
                                          ? blend(own, to, (w - 1.0 + kBlend) / kBlend)
                                          : own;
      const double s = orbitArcAt(box, standoff_m, from_rad) + w * orbitLength_m(box, standoff_m);
      const Eigen::Vector2d q = orbitPoint(box, standoff_m, s);
      const double z_W = z0 + (z1 - z0) * w;
      p.path_W.push_back(X_WY * Eigen::Vector3d(q.x(), q.y(), z_W - X_WY.translation().z()));
    }
  }
  for (std::size_t i = 1; i < p.path_W.size(); ++i)
    p.length_m += (p.path_W[i] - p.path_W[i - 1]).norm();
  return p;
}

std::vector<Eigen::Vector3d> pieceControlPoints(const std::vector<Eigen::Vector3d>& piece_W,
                                                const planning::SpeedLimits& limits) {
  std::vector<Eigen::Vector3d> points = piece_W;
  // Rest to max_speed: the jerk-limited ramp's distance, v^2 / (2 a) + v a / (2 j), and half as
  // much again.
  const double v = limits.max_speed_mps, a = limits.max_accel_mps2, j = limits.max_jerk_mps3;
  const double run_up_m = 1.5 * (v * v / (2.0 * a) + v * a / (2.0 * j));
  std::vector<double> s_m(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    s_m[i] = s_m[i - 1] + (points[i] - points[i - 1]).norm();
  const double length_m = points.empty() ? 0.0 : s_m.back();
  const double chord_m = std::min(run_up_m, 0.5 * length_m);
  // The points from the first to the first at least chord_m along, on their chord; the same at
  // the end.
  std::size_t k = 0;
  while (k + 1 < points.size() && s_m[k] < chord_m) ++k;
  for (std::size_t i = 1; i < k; ++i)
    points[i] = points[0] + (points[k] - points[0]) * (static_cast<double>(i) / k);
  std::size_t b = points.size() - 1;
  while (b > k && length_m - s_m[b] < chord_m) --b;
  const std::size_t last = points.size() - 1;
  for (std::size_t i = b + 1; i < last; ++i)
    points[i] = points[b] + (points[last] - points[b]) * (static_cast<double>(i - b) / (last - b));
  if (!points.empty()) {
    points.insert(points.begin(), 2, points.front());
    points.insert(points.end(), 2, points.back());
  }
  return points;
}

void resolveTowerPattern(Scenario& sc, const MissionKeys& keys,
                         const ClearanceMonitor::Geometry& geometry) {
  Mission& m = sc.mission;
  const WorldObject* tower = nullptr;
  for (const WorldObject& o : sc.world.objects) {
    if (o.name == m.tower) tower = &o;
  }
  if (tower == nullptr) keys.tower.fail("world has no tower named '" + m.tower + "'");
  const double inflation_m = planningInflation_m(sc);
  const CameraParams camera = sc.camera.value_or(CameraParams{});
  if (!keys.standoff_given)
    m.standoff_m = defaultTowerStandoff_m(camera, sc.inspection, inflation_m);
  if (m.standoff_m <= inflation_m) {
    std::ostringstream msg;
    msg << "a standoff of " << m.standoff_m << " m would fly within safety_radius + vehicle "
        << "radius = " << inflation_m << " m of tower '" << m.tower << "'; expected more than "
        << inflation_m << " m";
    keys.standoff.fail(msg.str());
  }
  const double min_z_m = sc.world.ground_height_m ? *sc.world.ground_height_m + inflation_m +
                                                        0.5 * sc.planner.resolution_m
                                                  : sc.world.bounds.min_W.z();
  {
    // The pattern's size, bounded before it is built: its levels from the tower's height, and
    // its points (about one a metre) from the perimeter of its box at the standoff, which no
    // section's orbit exceeds.
    const double spacing_m = levelSpacing_m(camera, m.standoff_m);
    const Eigen::Vector3d size_m = objectBox_W(*tower).sizes();
    const double levels = (size_m.z() + inflation_m +
                           topViewHeight_m(m.standoff_m, sc.inspection.max_incidence_deg)) /
                              spacing_m +
                          2.0;
    const double points =
        levels * (2.0 * (size_m.x() + size_m.y()) + 2.0 * std::numbers::pi * m.standoff_m + 2.0);
    if (!(levels <= kMaxTowerLevels && points <= kMaxTowerPatternPoints)) {
      std::ostringstream msg;
      msg << "the pattern round tower '" << m.tower << "' would have about " << levels << " levels "
          << spacing_m << " m apart and " << points << " points (the camera's "
          << "footprint at the standoff); expected at most " << kMaxTowerLevels << " levels and "
          << kMaxTowerPatternPoints << " points: "
          << (levels > kMaxTowerLevels
                  ? "raise the standoff or widen the camera"  // a narrow footprint
                  : "lower the standoff (each orbit is its perimeter long)");
      keys.standoff.fail(msg.str());
    }
  }
  const TowerPattern pattern =
      planTowerPattern(*tower, m.standoff_m, camera, sc.trajectory.max_speed_mps, m.start_W,
                       min_z_m, sc.inspection.max_incidence_deg);
  m.pattern_speed_mps = pattern.speed_mps;

  const std::vector<Eigen::Vector3d>& raw = pattern.path_W;
  if (!keepClearPieces(sc, geometry, raw)) {
    std::ostringstream msg;
    msg << "no clear orbit round tower '" << m.tower << "' at standoff " << m.standoff_m
        << " m: every point of its " << pattern.levels_z_m.size()
        << " levels is outside the world bounds or within safety_radius + vehicle radius = "
        << inflation_m << " m of an object (first: " << fmt(raw.front()) << ")";
    keys.standoff.fail(msg.str());
  }
  m.goal_W = m.start_W;
  m.returns = true;

  // Time and energy, estimated as a sortie's: each clear piece as the reference flies it (the
  // duration of its own curve, planning/bspline_trajectory.h: the speed its turns, climbs and
  // stops allow), and the transits (out, between pieces, back) straight, each from rest to rest
  // as they are flown (the planner's way round what lies between is longer).
  planning::BsplineTrajectoryOptions flown;
  flown.limits = {std::min(sc.trajectory.max_speed_mps, pattern.speed_mps),
                  sc.trajectory.max_accel_mps2, sc.trajectory.max_jerk_mps3};
  double pieces_s = 0.0, pieces_m = 0.0, transit_s = 0.0, transit_m = 0.0;
  const auto transit = [&](const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W) {
    transit_m += (to_W - from_W).norm();
    transit_s += planning::PolylineTrajectory({from_W, to_W}, flown.limits, 0.0).duration_s();
  };
  transit(m.start_W, m.track_W.front());
  transit(m.track_W.back(), m.start_W);
  for (std::size_t k = 0; k < m.track_pieces.size(); ++k) {
    const auto [begin, end] = m.track_pieces[k];
    const planning::BsplineTrajectory piece(
        planning::UniformCubicBspline(
            pieceControlPoints({m.track_W.begin() + static_cast<std::ptrdiff_t>(begin),
                                m.track_W.begin() + static_cast<std::ptrdiff_t>(end)},
                               flown.limits)),
        flown);
    pieces_s += piece.duration_s();
    pieces_m += piece.length_m();
    if (k > 0) transit(m.track_W[begin - 1], m.track_W[begin]);
  }
  const double time_s = transit_s + pieces_s;
  if (time_s > sc.sim.max_time_s) {
    std::ostringstream msg;
    msg << "the pattern round tower '" << m.tower << "' (" << pattern.levels_z_m.size()
        << " levels, " << m.track_pieces.size() << " clear pieces of " << pieces_m << " m flown in "
        << pieces_s << " s at most at " << flown.limits.max_speed_mps << " m/s, and " << transit_m
        << " m out, between and back) takes about " << time_s
        << " s, more than sim.max_time = " << sc.sim.max_time_s
        << " s: raise sim.max_time, or the standoff (fewer, longer levels)";
    keys.tower.fail(msg.str());
  }
  const SortieModel model = sortieModel(sc.vehicle, pattern.speed_mps, 0.0);
  const double climb_m = std::max(0.0, pattern.levels_z_m.back() - m.start_W.z());
  const SortieEnergy energy = sortieEnergy(sc.vehicle, model, time_s, climb_m, false);
  if (energy.reserve_pct && *energy.reserve_pct < 0.0) {
    std::ostringstream msg;
    msg << "the pattern round tower '" << m.tower << "' takes about " << time_s << " s and "
        << energy.energy_Wh << " Wh, more than the battery holds to its cut-off: raise the "
        << "standoff (fewer, longer levels) or fly a larger battery";
    keys.tower.fail(msg.str());
  }
}

}  // namespace uavsim::sim
