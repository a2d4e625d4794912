#include "sim/flight/camera_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/world/world_range.h"

namespace uavsim::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// The occlusion ray stops this far short of a surface sample (and of a conductor's surface), so
// that the target's own surface does not hide its sample.
constexpr double kOcclusionEpsilon_m = 0.02;
// Below this horizontal speed along_track holds its heading.
constexpr double kAlongTrackMinSpeed_mps = 0.5;
// Frames are counted in thousandths of a hertz (RateClock counts in integers).
constexpr int kMilliHz = 1000;
// The part of the field a group of conductors may span, so that the gimbal's lag and the
// vehicle's motion until the frame keep them in it.
constexpr double kConductorFieldFill = 0.8;
// nearest_unseen: the nearest resolvable samples whose line of sight is cast before a frame is
// aimed (within a lattice most are behind a member from any one place).
constexpr std::size_t kAimRayTries = 32;

GimbalPointing resolvePointing(GimbalPointing p, const Scenario& s) {
  if (p != GimbalPointing::kMission) return p;
  switch (s.mission.type) {
    case MissionType::kInspectLine:
      return GimbalPointing::kConductors;
    case MissionType::kInspectTower:
      return GimbalPointing::kNearestUnseen;
    default:
      return GimbalPointing::kNearestTarget;
  }
}

// The point of a polyline nearest p_W.
Eigen::Vector3d nearestOnPolyline(const std::vector<Eigen::Vector3d>& points,
                                  const Eigen::Vector3d& p_W) {
  Eigen::Vector3d best = points.front();
  double best2 = (best - p_W).squaredNorm();
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Eigen::Vector3d ab = points[k] - points[k - 1];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p_W - points[k - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d q = points[k - 1] + t * ab;
    const double d2 = (q - p_W).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = q;
    }
  }
  return best;
}

// The caster's beams see conductors with their axis alone, as a camera's pixel ray does.
RangeSensorParams cameraRays() {
  RangeSensorParams p;
  p.beam_divergence_rad = 0.0;
  p.min_return_fraction = 1.0;
  return p;
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

double towards(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

Eigen::Matrix3d yawPitch(double yaw_rad, double pitch_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Matrix3d rotationOf(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d rpy = rpy_deg * kDegToRad;
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The p-th quantile of `values` (sorted in place), linear between ranks.
double quantile(std::vector<double>& values, double p) {
  std::sort(values.begin(), values.end());
  const double at = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

}  // namespace

CameraStage::CameraStage(const FlightModel& model)
    : camera_(*model.scenario.camera),
      criteria_(model.scenario.inspection),
      pointing_(resolvePointing(camera_.gimbal.point_at, model.scenario)),
      samples_(model.world->inspectionSamples()),
      caster_(worldCaster(model.scenario.world, cameraRays(),
                          &model.world->rangeScene(wireModelOf(cameraRays())))),
      clock_(model.scenario.sim.physics_hz * kMilliHz,
             std::max(1, static_cast<int>(std::lround(camera_.rate_hz * kMilliHz)))),
      dt_s_(model.dt_s),
      max_range_m_(1e-3 * criteria_.gsd_mm * camera_.focal_px()),
      best_gsd_m_(samples_.samples.size(), std::numeric_limits<double>::infinity()),
      best_time_s_(samples_.samples.size(), 0.0),
      target_frames_(samples_.targets.size(), 0),
      target_seen_at_(samples_.targets.size(), -1) {
  const Scenario& s = model.scenario;
  // The gimbal starts at rpy_deg from the level body at the start's heading (level, yaw 0).
  yaw_rad_ = camera_.rpy_deg.z() * kDegToRad;
  pitch_rad_ = std::clamp(camera_.rpy_deg.y(), camera_.gimbal.pitch_limits_deg.x(),
                          camera_.gimbal.pitch_limits_deg.y()) *
               kDegToRad;
  // The first aim: the sample nearest the start.
  double nearest = std::numeric_limits<double>::infinity();
  for (const InspectionSample& sample : samples_.samples) {
    const double d2 = (sample.point.p_W - s.mission.start_W).squaredNorm();
    if (d2 < nearest) {
      nearest = d2;
      aim_W_ = sample.point.p_W;
      has_aim_ = true;
    }
  }
  if (pointing_ == GimbalPointing::kConductors && camera_.mount == CameraMount::kGimbal) {
    for (const std::size_t i : inspectionTargets(s.world).power_lines) {
      for (const std::vector<Eigen::Vector3d>& c : s.world.power_lines[i].conductor_points_W) {
        if (!c.empty()) conductors_.push_back(&c);
      }
    }
    if (aimAtConductors(s.mission.start_W)) has_aim_ = true;
  }
}

bool CameraStage::aimAtConductors(const Eigen::Vector3d& c_W) {
  struct Direction {
    double yaw_rad, pitch_rad, range_m;
  };
  std::vector<Direction> in_reach;
  for (const std::vector<Eigen::Vector3d>* c : conductors_) {
    const Eigen::Vector3d to = nearestOnPolyline(*c, c_W) - c_W;
    const double range_m = to.norm();
    if (range_m > max_range_m_ || range_m < 1e-9) continue;
    in_reach.push_back(
        {std::atan2(to.y(), to.x()), std::atan2(-to.z(), to.head<2>().norm()), range_m});
  }
  if (in_reach.empty()) return false;
  // Groups in order of pitch, each within the fill of the field in pitch and in yaw.
  std::sort(in_reach.begin(), in_reach.end(),
            [](const Direction& a, const Direction& b) { return a.pitch_rad < b.pitch_rad; });
  const double max_pitch_span = kConductorFieldFill * 2.0 * std::atan(camera_.vfovHalfTan());
  const double max_yaw_span = kConductorFieldFill * camera_.hfov_deg * kDegToRad;
  struct Group {
    std::size_t first = 0, count = 0;
    double yaw0 = 0.0, yaw_lo = 0.0, yaw_hi = 0.0;  // yaw_lo, yaw_hi: about yaw0
  };
  std::vector<Group> groups;
  for (std::size_t k = 0; k < in_reach.size(); ++k) {
    const Direction& dir = in_reach[k];
    if (!groups.empty()) {
      Group& g = groups.back();
      const double yaw = wrap(dir.yaw_rad - g.yaw0);
      const double lo = std::min(g.yaw_lo, yaw), hi = std::max(g.yaw_hi, yaw);
      if (dir.pitch_rad - in_reach[g.first].pitch_rad <= max_pitch_span &&
          hi - lo <= max_yaw_span) {
        g.yaw_lo = lo;
        g.yaw_hi = hi;
        ++g.count;
        continue;
      }
    }
    groups.push_back({k, 1, dir.yaw_rad, 0.0, 0.0});
  }
  const Group& g = groups[sweep_++ % groups.size()];
  const double yaw = g.yaw0 + 0.5 * (g.yaw_lo + g.yaw_hi);
  const double pitch =
      0.5 * (in_reach[g.first].pitch_rad + in_reach[g.first + g.count - 1].pitch_rad);
  double range_m = 0.0;
  for (std::size_t k = g.first; k < g.first + g.count; ++k) range_m += in_reach[k].range_m;
  range_m /= static_cast<double>(g.count);
  aim_W_ = c_W + range_m * (yawPitch(yaw, pitch) * Eigen::Vector3d::UnitX());
  return true;
}

void CameraStage::aimAtNearestUnseen(const Eigen::Vector3d& c_W) {
  // After the frame, so that what it saw is left out. Of the samples no frame has seen, the
  // nearest one c_W could resolve (in range, its incidence and its GSD from here within the
  // criteria, inside the gimbal's pitch limits) and has in view (a ray to it hits nothing closer,
  // tried nearest first for the kAimRayTries nearest): aiming at one it cannot (a member's top
  // seen edge-on from its own height, the tower's far side, a member behind another) would spend
  // the frame on nothing. Without one in view, the nearest resolvable; without one, the nearest
  // unseen (the nearest when all were seen).
  const double cos_max_incidence = std::cos(criteria_.max_incidence_deg * kDegToRad);
  const double sin_pitch_lo = std::sin(camera_.gimbal.pitch_limits_deg.x() * kDegToRad);
  const double sin_pitch_hi = std::sin(camera_.gimbal.pitch_limits_deg.y() * kDegToRad);
  const double max_gsd_m = 1e-3 * criteria_.gsd_mm, focal_px = camera_.focal_px();
  double nearest_unseen2 = std::numeric_limits<double>::infinity();
  resolvable_.clear();
  for (std::size_t i = 0; i < samples_.samples.size(); ++i) {
    if (std::isfinite(best_gsd_m_[i])) continue;
    const SurfacePoint& point = samples_.samples[i].point;
    const Eigen::Vector3d to = point.p_W - c_W;
    const double range2 = to.squaredNorm();
    if (range2 < nearest_unseen2) {
      nearest_unseen2 = range2;
      aim_W_ = point.p_W;
    }
    if (range2 > max_range_m_ * max_range_m_ || range2 < 1e-12) continue;
    const double range_m = std::sqrt(range2);
    const double along = to.dot(point.dir_W) / range_m;  // face: cos incidence; wire: along axis
    const double cos_incidence =
        point.wire_radius_m > 0.0 ? std::sqrt(std::max(0.0, 1.0 - along * along)) : std::abs(along);
    const double sin_pitch = -to.z() / range_m;
    if (cos_incidence < cos_max_incidence || range_m > max_gsd_m * focal_px * cos_incidence ||
        sin_pitch < sin_pitch_lo || sin_pitch > sin_pitch_hi) {
      continue;
    }
    resolvable_.emplace_back(range2, i);
  }
  if (resolvable_.empty()) return;
  const auto tries =
      resolvable_.begin() + static_cast<std::ptrdiff_t>(std::min(kAimRayTries, resolvable_.size()));
  std::partial_sort(resolvable_.begin(), tries, resolvable_.end());
  aim_W_ = samples_.samples[resolvable_.front().second].point.p_W;
  for (auto it = resolvable_.begin(); it != tries; ++it) {
    const SurfacePoint& point = samples_.samples[it->second].point;
    const double range_m = std::sqrt(it->first);
    const double stop_m = range_m - point.wire_radius_m - kOcclusionEpsilon_m;
    if (stop_m > 0.0 && caster_.cast(c_W, (point.p_W - c_W) / range_m, stop_m).range_m < stop_m) {
      continue;
    }
    aim_W_ = point.p_W;
    return;
  }
}

void CameraStage::update(const FlightModel& /*model*/, FlightData& d) {
  if (camera_.mount == CameraMount::kGimbal) slew(d, dt_s_);
  if (clock_.due(d.n)) takeFrame(d);
}

void CameraStage::slew(const FlightData& d, double dt_s) {
  double yaw_goal = yaw_rad_, pitch_goal = pitch_rad_;
  if (pointing_ != GimbalPointing::kAlongTrack) {
    if (!has_aim_) return;
    const Eigen::Vector3d to = aim_W_ - d.x.p_W;
    if (to.squaredNorm() < 1e-12) return;
    yaw_goal = std::atan2(to.y(), to.x());
    pitch_goal = std::atan2(-to.z(), to.head<2>().norm());
  } else {
    if (d.x.v_W.head<2>().norm() >= kAlongTrackMinSpeed_mps) {
      yaw_goal = std::atan2(d.x.v_W.y(), d.x.v_W.x());
    }
    pitch_goal = camera_.rpy_deg.y() * kDegToRad;
  }
  pitch_goal = std::clamp(pitch_goal, camera_.gimbal.pitch_limits_deg.x() * kDegToRad,
                          camera_.gimbal.pitch_limits_deg.y() * kDegToRad);
  const double max_step = camera_.gimbal.rate_limit_dps * kDegToRad * dt_s;
  const double yaw = wrap(yaw_rad_ + std::clamp(wrap(yaw_goal - yaw_rad_), -max_step, max_step));
  const double pitch = towards(pitch_rad_, pitch_goal, max_step);
  yaw_rate_radps_ = wrap(yaw - yaw_rad_) / dt_s;
  pitch_rate_radps_ = (pitch - pitch_rad_) / dt_s;
  yaw_rad_ = yaw;
  pitch_rad_ = pitch;
}

void CameraStage::takeFrame(const FlightData& d) {
  CameraFrame frame;
  Eigen::Matrix3d R_WM;
  if (camera_.mount == CameraMount::kGimbal) {
    // Stabilised: the gimbal cancels the body's attitude and holds its own yaw and pitch.
    R_WM = yawPitch(yaw_rad_, pitch_rad_);
    frame.omega_W = yaw_rate_radps_ * Eigen::Vector3d::UnitZ() +
                    pitch_rate_radps_ * (Eigen::AngleAxisd(yaw_rad_, Eigen::Vector3d::UnitZ()) *
                                         Eigen::Vector3d::UnitY());
  } else {
    const Eigen::Matrix3d R_WB = d.x.q_WB.toRotationMatrix();
    R_WM = R_WB * rotationOf(camera_.rpy_deg);
    frame.omega_W = R_WB * d.x.omega_B;
  }
  frame.X_WC.linear() = R_WM * opticalFromAxes();
  frame.X_WC.translation() = d.x.p_W;
  frame.v_W = d.x.v_W;
  last_X_WC_ = frame.X_WC;
  const Eigen::Vector3d c_W = d.x.p_W;
  const double max_range2 = max_range_m_ * max_range_m_;
  double nearest2 = std::numeric_limits<double>::infinity();
  bool blurred = false;
  for (std::size_t i = 0; i < samples_.samples.size(); ++i) {
    const InspectionSample& sample = samples_.samples[i];
    const double range2 = (sample.point.p_W - c_W).squaredNorm();
    if (range2 < nearest2) {
      nearest2 = range2;
      aim_W_ = sample.point.p_W;
    }
    if (range2 > max_range2) continue;
    const PointView view = viewPoint(camera_, frame, sample.point);
    if (!view.in_frustum || !resolves(view, criteria_)) continue;
    const bool sharp = view.blur_px <= criteria_.max_blur_px;
    const auto t = static_cast<std::size_t>(sample.target);
    const bool improves = sharp && view.gsd_m < best_gsd_m_[i];
    const bool counts_frame = sharp && target_seen_at_[t] != frames_;
    if (!improves && !counts_frame && (sharp || blurred)) continue;  // nothing to learn
    const double stop_m =
        view.range_m - sample.point.wire_radius_m - kOcclusionEpsilon_m;  // short of its surface
    if (stop_m > 0.0) {
      const Eigen::Vector3d dir = (sample.point.p_W - c_W) / view.range_m;
      if (caster_.cast(c_W, dir, stop_m).range_m < stop_m) continue;  // occluded
    }
    if (!sharp) {
      blurred = true;
      continue;
    }
    if (improves) {
      best_gsd_m_[i] = view.gsd_m;
      best_time_s_[i] = d.t_s;
    }
    if (counts_frame) {
      target_seen_at_[t] = frames_;
      ++target_frames_[t];
    }
  }
  if (!samples_.samples.empty()) has_aim_ = true;
  if (pointing_ == GimbalPointing::kConductors) aimAtConductors(c_W);
  // From where the next frame will be taken: half a metre on, at 1 m/s and 2 Hz, is the
  // difference between a member's top resolved and not.
  if (pointing_ == GimbalPointing::kNearestUnseen)
    aimAtNearestUnseen(c_W + d.x.v_W / camera_.rate_hz);
  if (blurred) ++blurred_frames_;
  ++frames_;
}

InspectionSummary CameraStage::summary() const {
  InspectionSummary s;
  s.frames = static_cast<int>(frames_);
  s.blurred_frames = blurred_frames_;
  s.samples = samples_.samples.size();
  std::size_t seen_all = 0;
  for (std::size_t t = 0; t < samples_.targets.size(); ++t) {
    const InspectionTarget& target = samples_.targets[t];
    TargetCoverage c;
    c.name = target.name;
    c.class_name = target.class_name;
    c.samples = target.count;
    c.frames = target_frames_[t];
    std::vector<double> gsd_mm;
    for (std::size_t i = target.first; i < target.first + target.count; ++i) {
      if (std::isfinite(best_gsd_m_[i])) gsd_mm.push_back(1000.0 * best_gsd_m_[i]);
    }
    seen_all += gsd_mm.size();
    c.coverage = target.count > 0 ? static_cast<double>(gsd_mm.size()) / target.count : 0.0;
    if (!gsd_mm.empty()) {
      c.gsd_mm_p50 = quantile(gsd_mm, 0.5);
      c.gsd_mm_p95 = quantile(gsd_mm, 0.95);
    }
    s.per_target.push_back(std::move(c));
  }
  s.coverage = s.samples > 0 ? static_cast<double>(seen_all) / s.samples : 0.0;
  return s;
}

std::vector<CoverageRow> CameraStage::coverage() const {
  std::vector<CoverageRow> rows;
  rows.reserve(samples_.samples.size());
  for (std::size_t i = 0; i < samples_.samples.size(); ++i) {
    const bool seen = std::isfinite(best_gsd_m_[i]);
    rows.push_back({static_cast<std::size_t>(samples_.samples[i].target),
                    samples_.samples[i].point.p_W, seen, seen ? 1000.0 * best_gsd_m_[i] : 0.0,
                    seen ? best_time_s_[i] : 0.0});
  }
  return rows;
}

}  // namespace uavsim::sim
