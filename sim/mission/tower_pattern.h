#pragma once

#include <Eigen/Core>
#include <vector>

#include "planning/trajectory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/model/world.h"
#include "sim/scenario/mission_keys.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/camera_model.h"

namespace uavsim::sim {

// The inspect_tower pattern (docs/inspection.md, "Inspecting a tower"): a helix round a
// tower, each turn `standoff` horizontally outside the tower's section at the heights it spans (the
// box, in the tower's own horizontal axes, of the tower's surface within the level's band), the
// levels and the pattern's speed derived from the camera's footprint at the standoff and an
// overlap.
struct TowerPattern {
  // Of the camera's footprint on a surface facing it at the standoff, that neighbouring frames
  // along a level share, and neighbouring levels when the camera does not aim at what is unseen.
  static constexpr double kOverlap = 0.5;
  Eigen::Vector2d footprint_m = Eigen::Vector2d::Zero();  // [W, H] x standoff / focal_px
  double level_spacing_m = 0.0;                           // levelSpacing_m(camera, standoff)
  double frame_spacing_m = 0.0;    // the pattern's speed / rate_hz along an orbit
  double speed_mps = 0.0;          // min(max_speed, (1 - kOverlap) x footprint width x rate_hz)
  std::vector<double> levels_z_m;  // bottom to top; the last one above the tower's top
  // The pattern's points about every metre: a helix, each turn from the start's side climbing
  // from one level to the next, the last turn level.
  std::vector<Eigen::Vector3d> path_W;
  double length_m = 0.0;
};

// The levels' spacing at `standoff_m`: the footprint's height where a gimbal aims each frame at
// what no frame has seen yet (point_at nearest_unseen, the inspect_tower default): the levels'
// frames tile a face, and a frame's aim pitches into what one level's view left (a member behind
// another, a face turned up or down) instead of re-seeing what the level below saw. Otherwise
// (1 - kOverlap) of it, so that a frame lost to blur or a member in the way leaves no hole.
double levelSpacing_m(const CameraParams& camera, double standoff_m);

// inspect_tower's standoff without the key: the one from which the faces of a member as far inside
// the tower's section as the orbit is outside it (2 d horizontally) are resolved at `gsd_mm`
// when seen at `max_incidence_deg` (a top or underside from above or below: range = 2 d / sin i,
// GSD = range / (f cos i)): d = gsd x f x sin(2 i) / 4; at least twice `inflation_m`.
double defaultTowerStandoff_m(const CameraParams& camera, const InspectionCriteria& criteria,
                              double inflation_m);

// How far above a tower's top its top level must be for the faces on top to be seen from the
// orbit, `standoff_m` out, within `max_incidence_deg` of their normal: standoff / tan(incidence).
double topViewHeight_m(double standoff_m, double max_incidence_deg);

// The pattern round `tower` at `standoff_m` (> 0) for `camera` (its focal length, footprint and
// rate), flown at most at `max_speed_mps`; orbits start at the azimuth of `start_W` about the
// tower's axis. Levels are kept `min_height_m` above the ground (when the world has one); the
// last is at least topViewHeight_m() above the top.
TowerPattern planTowerPattern(const WorldObject& tower, double standoff_m,
                              const CameraParams& camera, double max_speed_mps,
                              const Eigen::Vector3d& start_W, double min_z_m,
                              double max_incidence_deg);

// The control points of a curve flown from rest to rest through `piece_W` (points about a metre
// apart along a curve of continuous curvature, as a pattern's clear pieces are): the points
// themselves (their uniform cubic B-spline lies about L^2 / (6 R) inside an arc of radius R for
// points L apart, 3 cm at 1 m and 5 m, and its curvature is continuous), the ends three times,
// and the first and last stretch on the chord, long enough to reach `limits.max_speed` from rest
// within the acceleration and jerk limits: the reference (planning/bspline_trajectory.h) flies a
// curved stretch at one speed, which it could not reach from rest on a curve. The chords lie
// inside the curve by at most their length^2 / (8 R).
std::vector<Eigen::Vector3d> pieceControlPoints(const std::vector<Eigen::Vector3d>& piece_W,
                                                const planning::SpeedLimits& limits);

// The inspect_tower mission's geometry (called by resolveMissionGeometry): the pattern for the
// scenario's camera (the default camera without one), cut into the pieces clear of everything
// by safety_radius + vehicle radius and inside the bounds (Mission::track_W, track_pieces: the
// planner flies round what lies between two, such as conductors attached to the tower), flown
// from start and back to it (goal_W = start_W). Throws LoadError at mission.standoff when the
// standoff is within that inflation of the tower or leaves no clear piece, and at mission.tower
// when the pattern would outlast sim.max_time or the battery.
void resolveTowerPattern(Scenario& scenario, const MissionKeys& keys,
                         const ClearanceMonitor::Geometry& geometry);

}  // namespace uavsim::sim
