#include "sim/physics/endurance.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>

#include "control/gravity.h"
#include "sim/physics/battery.h"
#include "sim/physics/rotor_aero.h"

namespace uavsim::sim {
namespace {

constexpr double kStep_s = 0.1;

// The net force in world axes on the vehicle pitched by theta with four rotors at w, flying
// along +x_W at u through still air: thrust, the rotor terms (with vehicle.aero full) and the
// body drag, less the weight.
Eigen::Vector3d netForce_W(const VehicleParams& p, double theta, double w, double u) {
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).matrix();
  const Eigen::Vector3d v_air_B = R_WB.transpose() * Eigen::Vector3d(u, 0.0, 0.0);
  Eigen::Vector3d f_B(0.0, 0.0, 4.0 * p.kf_N_per_radps2 * w * w);
  if (p.aero.model == AeroModel::kFull) f_B += 4.0 * rotorAeroWrench(p.aero, w, v_air_B).force_B;
  f_B -= p.drag_N_per_mps2.cwiseProduct(v_air_B) * v_air_B.norm();
  return R_WB * f_B - Eigen::Vector3d(0.0, 0.0, p.mass_kg * control::kStandardGravity_mps2);
}

}  // namespace

LevelFlight levelFlight(const VehicleParams& p, double u) {
  double theta = 0.0;
  double w = std::sqrt(p.mass_kg * control::kStandardGravity_mps2 / (4.0 * p.kf_N_per_radps2));
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector3d r = netForce_W(p, theta, w, u);
    if (std::abs(r.x()) + std::abs(r.z()) < 1e-10) break;
    const double h_theta = 1e-7, h_w = 1e-4;
    const Eigen::Vector3d d_theta = (netForce_W(p, theta + h_theta, w, u) - r) / h_theta;
    const Eigen::Vector3d d_w = (netForce_W(p, theta, w + h_w, u) - r) / h_w;
    Eigen::Matrix2d J;
    J << d_theta.x(), d_w.x(), d_theta.z(), d_w.z();
    const Eigen::Vector2d step = J.partialPivLu().solve(Eigen::Vector2d(r.x(), r.z()));
    theta -= step[0];
    w -= step[1];
  }
  LevelFlight out;
  out.pitch_rad = theta;
  out.rotor_speed_radps = w;
  out.shaft_power_W = 4.0 * p.km_Nm_per_radps2 * w * w * w;
  out.electrical_power_W =
      (p.battery ? Battery(*p.battery).electricalPower_W(out.shaft_power_W) : out.shaft_power_W) +
      p.avionics_power_W;
  return out;
}

Endurance enduranceAt(const BatteryParams& params, double power_W) {
  Battery b(params);
  Endurance e;
  while (b.drawPower(power_W, kStep_s)) e.time_s += kStep_s;
  e.energy_Wh = power_W * e.time_s / 3600.0;
  return e;
}

double chargeLeftAfter(const BatteryParams& params, double power_W, double time_s) {
  Battery b(params);
  for (double t = 0.0; t < time_s; t += kStep_s) {
    if (!b.drawPower(power_W, std::min(kStep_s, time_s - t))) return 0.0;
  }
  return b.remainingFraction();
}

}  // namespace uavsim::sim
