#include "sim/physics/ground_effect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace uavsim::sim {
namespace {

constexpr double kRotorSignX[4] = {1.0, -1.0, -1.0, 1.0};
constexpr double kRotorSignY[4] = {1.0, 1.0, -1.0, -1.0};
constexpr double kCutoffRadii = 5.0;

double cheesemanBennett(double rotor_radius_m, double height_m) {
  const double ratio = rotor_radius_m / (4.0 * height_m);
  return 1.0 / (1.0 - ratio * ratio);
}

}  // namespace

GroundEffect::GroundEffect(const VehicleParams& vehicle, std::optional<double> ground_height_m,
                           std::vector<Surface> pads)
    : rotor_radius_m_(vehicle.rotor_radius_m),
      rotor_offset_m_(vehicle.arm_length_m / std::sqrt(2.0)),
      ground_height_m_(ground_height_m),
      pads_(std::move(pads)) {
  highest_surface_m_ = ground_height_m_.value_or(-std::numeric_limits<double>::infinity());
  for (const Surface& pad : pads_) highest_surface_m_ = std::max(highest_surface_m_, pad.z_m);
}

double GroundEffect::factor(double rotor_radius_m, double height_m) {
  const double cutoff_m = kCutoffRadii * rotor_radius_m;
  if (!(rotor_radius_m > 0.0) || !(height_m < cutoff_m)) return 1.0;
  const double z_m = std::max(height_m, 0.5 * rotor_radius_m);
  return cheesemanBennett(rotor_radius_m, z_m) - cheesemanBennett(rotor_radius_m, cutoff_m) + 1.0;
}

Eigen::Vector4d GroundEffect::factors(const Eigen::Vector3d& p_W,
                                      const Eigen::Quaterniond& q_WB) const {
  Eigen::Vector4d out = Eigen::Vector4d::Ones();
  if (!(rotor_radius_m_ > 0.0)) return out;
  // Cheap rejection: every rotor is within the arm length of the centre.
  const double reach_m = kCutoffRadii * rotor_radius_m_ + std::sqrt(2.0) * rotor_offset_m_;
  if (p_W.z() - highest_surface_m_ > reach_m) return out;

  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d hub_W =
        p_W + R_WB * Eigen::Vector3d(kRotorSignX[k] * rotor_offset_m_,
                                     kRotorSignY[k] * rotor_offset_m_, 0.0);
    // The highest surface below the hub.
    double surface_m = ground_height_m_.value_or(-std::numeric_limits<double>::infinity());
    for (const Surface& pad : pads_) {
      const bool over = (hub_W.head<2>().array() >= pad.min_W.array()).all() &&
                        (hub_W.head<2>().array() <= pad.max_W.array()).all();
      if (over && pad.z_m <= hub_W.z()) surface_m = std::max(surface_m, pad.z_m);
    }
    if (std::isfinite(surface_m)) out[k] = factor(rotor_radius_m_, hub_W.z() - surface_m);
  }
  return out;
}

}  // namespace uavsim::sim
