#include "sim/sensors/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace

Eigen::Isometry3d RangeSensorParams::X_BS() const {
  const Eigen::Vector3d rpy = mount_rpy_deg * kDegToRad;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = mount_xyz_m;
  return X;
}

double RangeSensorParams::wireDetectionRange_m(double wire_radius_m) const {
  // 2 r_wire >= f * 2 r_footprint(d) = f * divergence * d.
  if (beam_divergence_rad <= 0.0 || min_return_fraction <= 0.0) return max_range_m;
  return std::min(max_range_m, 2.0 * wire_radius_m / (min_return_fraction * beam_divergence_rad));
}

void RangeSensorParams::validate() const {
  constexpr const char* kOwner = "range sensor";
  requireAtLeast(horizontal_beams, 1, kOwner, "horizontal_beams");
  requireAtLeast(vertical_beams, 1, kOwner, "vertical_beams");
  // A pinhole image spans less than a half-space; a lidar turns full circle.
  const bool lidar = type == RangeSensorType::kLidar;
  const Ends camera = lidar ? Ends::kOpenLow : Ends::kOpen;
  requireInRange(horizontal_fov_deg, 0.0, lidar ? 360.0 : 180.0, kOwner, "horizontal_fov_deg",
                 camera);
  requireInRange(vertical_fov_deg, 0.0, 180.0, kOwner, "vertical_fov_deg", camera);
  requireNonNegative(min_range_m, kOwner, "min_range_m");
  requireAbove(max_range_m, min_range_m, kOwner, "max_range_m", "min_range");
  requireInRange(max_range_m, 0.0, kMaxRange_m, kOwner, "max_range_m", Ends::kOpenLow);
  requirePositive(rate_hz, kOwner, "rate_hz");
  requireNonNegative(sigma_m, kOwner, "sigma_m");
  requireInRange(dropout, 0.0, 1.0, kOwner, "dropout", Ends::kOpenHigh);
  requireInRange(beam_divergence_rad, 0.0, kMaxBeamDivergence_rad, kOwner, "beam_divergence_rad");
  requireInRange(min_return_fraction, 0.0, 1.0, kOwner, "min_return_fraction", Ends::kOpenLow);
}

RangeSensorParams rangeSensorDefaults(RangeSensorType type) {
  RangeSensorParams p;
  p.type = type;
  if (type == RangeSensorType::kDepth) {
    p.horizontal_fov_deg = 87.0;
    p.vertical_fov_deg = 58.0;
    p.horizontal_beams = 64;
    p.vertical_beams = 48;
    p.min_range_m = 0.3;
    p.max_range_m = 10.0;
    p.rate_hz = 30.0;
    p.sigma_m = 0.02;
    p.beam_divergence_rad = 87.0 * kDegToRad / 64.0;
  }
  return p;
}

RangeSensorType presetType(RangeSensorPreset preset) {
  return preset == RangeSensorPreset::kVlp16 ? RangeSensorType::kLidar : RangeSensorType::kDepth;
}

RangeSensorParams rangeSensorPreset(RangeSensorPreset preset) {
  RangeSensorParams p = rangeSensorDefaults(presetType(preset));
  p.discretize = true;
  if (preset == RangeSensorPreset::kVlp16) {
    p.horizontal_beams = 1800;
  } else {
    p.horizontal_beams = 640;
    p.vertical_beams = 480;
    p.beam_divergence_rad = 87.0 * kDegToRad / 640.0;
  }
  return p;
}

RangeSensor::RangeSensor(const RangeSensorParams& params, std::uint64_t seed)
    : params_(params), X_BS_(params.X_BS()), noise_(seed) {
  const RangeSensorParams& p = params_;
  p.validate();
  const int nh = p.horizontal_beams;
  const int nv = p.vertical_beams;
  const double h_rad = p.horizontal_fov_deg * kDegToRad;
  const double v_rad = p.vertical_fov_deg * kDegToRad;
  beams_S_.reserve(static_cast<std::size_t>(nh) * nv);
  if (p.type == RangeSensorType::kLidar) {
    // A full turn has no repeated end column; a partial one spans its field end to end.
    const bool full_turn = p.horizontal_fov_deg >= 360.0;
    const double az_step = nh == 1 ? 0.0 : h_rad / (full_turn ? nh : nh - 1);
    const double el_step = nv == 1 ? 0.0 : v_rad / (nv - 1);
    for (int r = 0; r < nv; ++r) {
      const double el = nv == 1 ? 0.0 : -0.5 * v_rad + r * el_step;
      for (int c = 0; c < nh; ++c) {
        const double az = (full_turn ? -std::numbers::pi : -0.5 * h_rad) + c * az_step;
        beams_S_.emplace_back(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      }
    }
  } else {
    // Pixel centres of a pinhole image: rows top to bottom, columns left to right.
    const double tx = std::tan(0.5 * h_rad);
    const double ty = std::tan(0.5 * v_rad);
    for (int r = 0; r < nv; ++r) {
      const double z = ty * (1.0 - 2.0 * (r + 0.5) / nv);
      for (int c = 0; c < nh; ++c) {
        const double y = tx * (1.0 - 2.0 * (c + 0.5) / nh);
        beams_S_.push_back(Eigen::Vector3d(1.0, y, z).normalized());
      }
    }
  }
}

void RangeSensor::measure(const std::vector<double>& true_range_m, std::vector<RangeReturn>& out) {
  const RangeSensorParams& p = params_;
  out.resize(true_range_m.size());
  for (std::size_t i = 0; i < true_range_m.size(); ++i) {
    const double u = noise_.uniform();
    const double n = noise_.next();
    const double d = true_range_m[i];
    RangeReturn& r = out[i];
    if (u < p.dropout || d < p.min_range_m) {
      r = {RangeReturn::Kind::kDropout, 0.0};
    } else if (!(d <= p.max_range_m)) {
      r = {RangeReturn::Kind::kNoHit, p.max_range_m};
    } else {
      r = {RangeReturn::Kind::kHit, std::max(0.0, d + p.sigma_m * n)};
    }
  }
}

}  // namespace uavsim::sim
