#include "sim/wind_field.h"

#include <cmath>
#include <numbers>

namespace uavsim::sim {

Eigen::Vector3d WindField::velocity_W(double t_s, const Eigen::Vector3d& /*p_W*/) const {
  Eigen::Vector3d v_W = params_.mean_mps;
  for (const Gust& g : params_.gusts) {
    const double tau = t_s - g.start_s;
    if (tau < 0.0 || tau > g.duration_s) continue;
    v_W += g.amplitude_mps * 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * tau / g.duration_s));
  }
  return v_W;
}

}  // namespace uavsim::sim
