#include "sim/physics/wind_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace uavsim::sim {

WindField::WindField(const WindParams& params, std::optional<double> ground_height_m, double dt_s,
                     std::uint64_t seed)
    : params_(params), ground_m_(ground_height_m.value_or(0.0)) {
  const Eigen::Vector2d horizontal = params.mean_mps.head<2>();
  if (horizontal.norm() > 0.0) {
    const Eigen::Vector2d u = horizontal.normalized();
    R_WT_ << u.x(), -u.y(), 0.0, u.y(), u.x(), 0.0, 0.0, 0.0, 1.0;
  }
  switch (params.turbulence) {
    case Turbulence::kNone:
      return;
    case Turbulence::kLight:
      w20_mps_ = DrydenTurbulence::kW20Light_mps;
      break;
    case Turbulence::kModerate:
      w20_mps_ = DrydenTurbulence::kW20Moderate_mps;
      break;
    case Turbulence::kSevere:
      w20_mps_ = DrydenTurbulence::kW20Severe_mps;
      break;
    case Turbulence::kExplicit:
      turbulence_.emplace(
          DrydenTurbulence::Intensity{params.turbulence_sigma_mps, params.turbulence_length_m},
          params.mean_mps.norm(), dt_s, seed);
      return;
  }
  // Built at the reference height; advance() follows the vehicle's height.
  turbulence_.emplace(DrydenTurbulence::lowAltitude(w20_mps_, params.reference_height_m),
                      params.mean_mps.norm(), dt_s, seed);
}

double WindField::height_m(const Eigen::Vector3d& p_W) const {
  return std::max(p_W.z() - ground_m_, 0.1);
}

Eigen::Vector3d WindField::steady_W(double t_s, const Eigen::Vector3d& p_W) const {
  // Still air has no profile: skipping the power is exact, as 0 times any shear is 0.
  const double shear =
      params_.shear_exponent == 0.0 || params_.mean_mps.isZero(0.0)
          ? 1.0
          : std::pow(height_m(p_W) / params_.reference_height_m, params_.shear_exponent);
  Eigen::Vector3d v_W = params_.mean_mps * shear;
  for (const Gust& g : params_.gusts) {
    const double tau = t_s - g.start_s;
    if (tau < 0.0 || tau > g.duration_s) continue;
    v_W += g.amplitude_mps * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau / g.duration_s));
  }
  return v_W;
}

const Eigen::Vector3d& WindField::advance(double t_s, const Eigen::Vector3d& p_W) {
  velocity_W_ = steady_W(t_s, p_W);
  if (turbulence_) {
    if (params_.turbulence != Turbulence::kExplicit) {
      turbulence_->setIntensity(DrydenTurbulence::lowAltitude(w20_mps_, height_m(p_W)));
    }
    velocity_W_ += R_WT_ * turbulence_->step();
  }
  return velocity_W_;
}

}  // namespace uavsim::sim
