#include "control/mpc_controller.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "control/aero_model.h"

namespace uavsim::control {
namespace {

CascadeGains withoutModelTerms(CascadeGains gains) {
  gains.terms = ModelTerms{false, false, false, false, {}};
  return gains;
}

}  // namespace

MpcController::MpcController(const MpcParams& params, const CascadeGains& gains,
                             const VehicleConfig& vehicle)
    : mpc_(params),
      inner_(withoutModelTerms(gains), vehicle),
      drag_prediction_(gains.terms.drag_feedforward),
      rotor_speed_radps_(rotorSpeed_radps(inner_.vehicle(), inner_.vehicle().hoverThrust_N())),
      d_steps_W_(Eigen::Matrix3Xd::Zero(3, params.horizon_steps)) {}

Eigen::Vector3d MpcController::airAcceleration_W(const Eigen::Matrix3d& R_WB,
                                                 const Eigen::Vector3d& v_W) const {
  if (!drag_prediction_) return Eigen::Vector3d::Zero();
  const VehicleConfig& v = inner_.vehicle();
  return R_WB *
         aeroWrench_B(v, R_WB.transpose() * v_W, rotor_speed_radps_, Eigen::Vector3d::Zero())
             .force_B /
         v.mass_kg;
}

Eigen::Vector3d MpcController::fallback(const VehicleState& estimate,
                                        const ReferencePoint& ref0) const {
  const LoopGains& pos = inner_.gains().position;
  Eigen::Vector3d a_W = ref0.a_W + pos.kp.cwiseProduct(ref0.p_W - estimate.p_W) +
                        pos.kd.cwiseProduct(ref0.v_W - estimate.v_W) - d_steps_W_.col(0);
  const double face = mpc_.horizontalFace_mps2();
  const double horizontal = a_W.head<2>().norm();
  if (horizontal > face) a_W.head<2>() *= face / horizontal;
  a_W.z() =
      std::clamp(a_W.z(), -mpc_.params().max_down_accel_mps2, mpc_.params().max_up_accel_mps2);
  return a_W;
}

ControlOutput MpcController::update(const VehicleState& estimate,
                                    const std::vector<ReferencePoint>& preview, double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("MpcController::update dt_s is " + std::to_string(dt_s) +
                                "; pass a time step > 0 seconds");
  }
  if (static_cast<int>(preview.size()) != mpc_.horizon() + 1) {
    throw std::invalid_argument("MpcController::update: the preview has " +
                                std::to_string(preview.size()) + " points; expected " +
                                std::to_string(mpc_.horizon() + 1));
  }
  bool finite = estimate.p_W.allFinite() && estimate.v_W.allFinite();
  for (const ReferencePoint& r : preview) {
    finite = finite && r.p_W.allFinite() && r.v_W.allFinite() && r.a_W.allFinite();
  }
  if (!finite) {
    ControlOutput out;
    out.input_fault = true;
    out.rotor_thrust_N.setConstant(inner_.vehicle().min_rotor_thrust_N);
    return out;
  }
  const MpcParams& p = mpc_.params();
  const Eigen::Matrix3d R_WB = estimate.q_WB.normalized().toRotationMatrix();
  if (have_previous_) {
    const Eigen::Vector3d innovation =
        (estimate.v_W - v_prev_W_) / dt_s - a_cmd_prev_W_ - airAcceleration_W(R_WB, v_prev_W_);
    const double alpha = dt_s / (p.disturbance_time_constant_s + dt_s);
    d_W_ += alpha * (innovation - d_W_);
    d_W_ = d_W_.cwiseMax(-p.max_disturbance_mps2).cwiseMin(p.max_disturbance_mps2);
  }

  since_solve_s_ += dt_s;
  solved_ = !have_previous_ || since_solve_s_ >= p.solve_period_s - 1e-9;
  if (solved_) {
    since_solve_s_ = 0.0;
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    for (int k = 0; k < mpc_.horizon(); ++k) {
      d_steps_W_.col(k) = d_W_ + airAcceleration_W(R_WB, k == 0 ? estimate.v_W : preview[k].v_W);
    }
    last_ = mpc_.solveStepwise(estimate.p_W, estimate.v_W, d_steps_W_, preview);
    last_solve_us_ = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    fell_back_ = !last_.optimal;
    a_hold_W_ = last_.a_W.col(0);
    if (fell_back_) {
      ++fallbacks_;
      a_hold_W_ = fallback(estimate, preview.front());
      last_.a_W.colwise() = a_hold_W_;
    }
  }
  const Eigen::Vector3d a_W = a_hold_W_;

  const ControlOutput out = inner_.updateAcceleration(estimate, a_W, preview.front(), dt_s);
  if (!out.input_fault) {
    const VehicleConfig& v = inner_.vehicle();
    a_cmd_prev_W_ = out.thrust_W_N / v.mass_kg - Eigen::Vector3d(0.0, 0.0, v.gravity_mps2);
    rotor_speed_radps_ = rotorSpeed_radps(v, out.collective_N);
    v_prev_W_ = estimate.v_W;
    have_previous_ = true;
  }
  return out;
}

}  // namespace uavsim::control
