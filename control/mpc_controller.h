#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "control/cascade_controller.h"
#include "control/linear_mpc.h"

namespace uavsim::control {

// The MPC comparator of the inspection study's Table 4 (its "quadratic programming method";
// docs/control.md): LinearMpc's first acceleration, solved by Clp every params.solve_period_s
// (the MPC's control step) and held in between, fed at every update to the cascade's
// thrust-vector, attitude and rate loops in place of its position PID. The
// disturbance d_k the QP predicts with is, with gains.terms.drag_feedforward (the default), the
// air force of the controller's drag model (aero_model.h, still air, the present attitude and
// rotor speed) at the reference's velocity of step k, plus what that model misses: the measured
// minus the commanded acceleration less the modelled air force, low-passed (offset-free: without
// it, wind and drag leave a steady offset). Without drag_feedforward, d is that low-passed
// difference alone, the same at every step.
// A solve that Clp does not report optimal falls back to a PD law on the first reference point
// (the cascade's position kp and kd), clipped to the QP's acceleration bounds, and starts the
// next solve from a fresh basis.
class MpcController {
 public:
  // Throws std::invalid_argument for invalid parameters, gains or vehicle.
  MpcController(const MpcParams& params, const CascadeGains& gains, const VehicleConfig& vehicle);

  // One control step; preview[k] is the reference at t + k params.step_s, k = 0..N.
  ControlOutput update(const VehicleState& estimate, const std::vector<ReferencePoint>& preview,
                       double dt_s);

  const MpcSolution& lastSolution() const { return last_; }
  bool solvedLastUpdate() const { return solved_; }  // whether the last update ran the QP
  bool lastFellBack() const { return fell_back_; }
  double lastSolve_us() const { return last_solve_us_; }  // Clp's primal(), wall time
  std::size_t fallbacks() const { return fallbacks_; }
  const Eigen::Vector3d& disturbance_W() const { return d_W_; }
  const LinearMpc& qp() const { return mpc_; }

 private:
  Eigen::Vector3d fallback(const VehicleState& estimate, const ReferencePoint& ref0) const;
  // The modelled air force per unit mass at velocity v_W (still air), at attitude R_WB and the
  // rotor speed of the last collective (0 without the drag prediction).
  Eigen::Vector3d airAcceleration_W(const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& v_W) const;

  LinearMpc mpc_;
  CascadeController inner_;
  MpcSolution last_;
  bool fell_back_ = false;
  bool solved_ = false;
  double since_solve_s_ = 0.0;
  Eigen::Vector3d a_hold_W_ = Eigen::Vector3d::Zero();
  double last_solve_us_ = 0.0;
  std::size_t fallbacks_ = 0;
  Eigen::Vector3d d_W_ = Eigen::Vector3d::Zero();  // what the drag model misses
  bool drag_prediction_;
  double rotor_speed_radps_;
  Eigen::Matrix3Xd d_steps_W_;  // d_k, k = 0..N-1
  bool have_previous_ = false;
  Eigen::Vector3d v_prev_W_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_cmd_prev_W_ = Eigen::Vector3d::Zero();
};

}  // namespace uavsim::control
