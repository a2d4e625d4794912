#pragma once

#include <Eigen/Core>

namespace uavsim::control {

// What the mixer made of a demand.
struct MixerOutput {
  Eigen::Vector4d rotor_thrust_N = Eigen::Vector4d::Zero();  // each in [min, max]
  // The wrench the rotor thrusts actually produce (allocation * rotor_thrust_N);
  // equal to the demand unless saturated.
  double collective_N = 0.0;
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();
  // Fraction of the demanded yaw moment kept, in [0, 1].
  double yaw_fraction = 1.0;
  // Fraction of the demanded roll/pitch moment kept, in [0, 1].
  double roll_pitch_fraction = 1.0;
  bool saturated = false;  // the demand did not fit and something was given up
};

// Control allocation of a quadcopter in X configuration (sim/vehicle_params.h).
// Body frame FLU. Rotor k = 0..3 sits at azimuth 45 + 90 k degrees (front-left,
// rear-left, rear-right, front-right), arm length L from the centre, and pushes
// T_k along +z_B. Spins are [+1, -1, +1, -1] (+1 counter-clockwise seen from above);
// a rotor's drag torque on the body is -spin_k * (km / kf) * T_k about z_B.
//
// With d = L / sqrt(2) and c = km / kf the allocation matrix maps [T_0..T_3] to
// [T, Mx, My, Mz]:
//   T  =  T0 + T1 + T2 + T3
//   Mx =  d (T0 + T1 - T2 - T3)      (y_k T_k: thrust on the left lifts the left side)
//   My =  d (-T0 + T1 + T2 - T3)     (-x_k T_k: thrust at the rear pitches nose down)
//   Mz =  c (-T0 + T1 - T2 + T3)
//
// Saturation, in this order of priority (what is given up first comes last):
//   1. collective thrust and roll/pitch moments as demanded, yaw as demanded;
//   2. yaw is scaled down, to zero if need be, keeping the rest exactly;
//   3. if roll/pitch with the demanded collective still does not fit, the collective
//      is shifted (up or down, as little as possible) so the whole roll/pitch moment
//      fits; this is PX4's choice: attitude authority keeps the thrust vector
//      pointing where the position loop needs it, while a brief collective error is
//      a small altitude error that the position loop corrects;
//   4. if the roll/pitch demand is wider than the thrust range itself, it is scaled
//      down (direction kept) to fill the range exactly, and the collective is what
//      that leaves.
// After 3 and 4 the yaw moment gets whatever room is left, as in 2.
class Mixer {
 public:
  // Throws std::invalid_argument unless arm_length_m > 0, km_over_kf_m > 0 and
  // 0 <= min_rotor_thrust_N < max_rotor_thrust_N, all finite.
  Mixer(double arm_length_m, double km_over_kf_m, double min_rotor_thrust_N,
        double max_rotor_thrust_N);

  // Rotor thrusts for a demanded collective thrust (along +z_B) and body moment.
  MixerOutput mix(double collective_N, const Eigen::Vector3d& moment_B_Nm) const;

  // [T_0..T_3] -> [T, Mx, My, Mz], and back.
  const Eigen::Matrix4d& allocation() const { return allocation_; }
  const Eigen::Matrix4d& allocationInverse() const { return allocation_inverse_; }

  // Rotor k's position in the body frame and spin direction (+1 counter-clockwise).
  Eigen::Vector3d rotorPosition_B(int k) const;
  static double spin(int k) { return (k % 2 == 0) ? 1.0 : -1.0; }

  double minRotorThrust_N() const { return min_rotor_thrust_N_; }
  double maxRotorThrust_N() const { return max_rotor_thrust_N_; }

 private:
  double arm_length_m_;
  double min_rotor_thrust_N_;
  double max_rotor_thrust_N_;
  Eigen::Matrix4d allocation_;
  Eigen::Matrix4d allocation_inverse_;
};

}  // namespace uavsim::control
