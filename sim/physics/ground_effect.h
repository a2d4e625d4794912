#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "sim/physics/vehicle_params.h"

namespace uavsim::sim {

// Rotor thrust near a surface below it, after Cheeseman and Bennett (1955): a rotor of radius
// R whose hub is z above the surface gives T / T_inf = 1 / (1 - (R / 4z)^2) at the same power.
// The surfaces are the ground plane and the tops of the landing pads (the ones a vehicle lands
// on); roofs and other obstacles are not modelled. Two choices keep it usable in a loop: the
// effect is shifted down so that it vanishes, continuously, at z = 5R (where the formula gives
// +0.25 %), and z is clamped at R / 2 (4 / 3 before the shift), the lower end of the formula's
// validity. The rotor hubs lie in the body's x-y plane through the centre of mass.
class GroundEffect {
 public:
  // A surface the rotors feel: an axis-aligned rectangle, its top at z_m.
  struct Surface {
    Eigen::Vector2d min_W;
    Eigen::Vector2d max_W;
    double z_m;
  };

  // `ground_height_m` none: no ground plane; `pads`: the landing pads' tops.
  GroundEffect(const VehicleParams& vehicle, std::optional<double> ground_height_m,
               std::vector<Surface> pads);

  // Per-rotor thrust factors (>= 1) at the body pose.
  Eigen::Vector4d factors(const Eigen::Vector3d& p_W, const Eigen::Quaterniond& q_WB) const;

  // The factor of one rotor of radius rotor_radius_m whose hub is height_m above a surface.
  static double factor(double rotor_radius_m, double height_m);

 private:
  double rotor_radius_m_;
  double rotor_offset_m_;  // arm length projected on x_B and y_B
  std::optional<double> ground_height_m_;
  std::vector<Surface> pads_;
  double highest_surface_m_;  // of the ground and every pad: above it by 5 R plus the arm, none
};

}  // namespace uavsim::sim
