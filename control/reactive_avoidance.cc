#include "control/reactive_avoidance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/require.h"

namespace uavsim::control {
namespace {

// Below this the separation has no usable direction (metres).
constexpr double kDegenerate_m = 1e-6;
constexpr double kSideChosen_m = 0.05;  // an offset this large has taken its side
// An offset and rate this small count as back on the global path.
constexpr double kRestEpsilon = 1e-9;

// A dodge direction when the predicted separation has none: across the relative motion,
// staying level if possible (climbing or diving costs more and nears the ground).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& w_W, bool vertical_dodge) {
  const double horizontal = std::hypot(w_W.x(), w_W.y());
  if (horizontal > 1e-9) return Eigen::Vector3d(-w_W.y(), w_W.x(), 0.0) / horizontal;
  if (w_W.norm() > 1e-9 || !vertical_dodge) return Eigen::Vector3d::UnitX();
  return Eigen::Vector3d::UnitZ();
}

}  // namespace

void ReactiveParams::validate() const {
  requireNonNegative(safety_radius_m, "ReactiveAvoidance", "safety_radius_m");
  requirePositive(horizon_s, "ReactiveAvoidance", "horizon_s");
  requirePositive(max_offset_m, "ReactiveAvoidance", "max_offset_m");
  requireNonNegative(vehicle_radius_m, "ReactiveAvoidance", "vehicle_radius_m");
  requirePositive(max_speed_mps, "ReactiveAvoidance", "max_speed_mps");
  requirePositive(max_accel_mps2, "ReactiveAvoidance", "max_accel_mps2");
}

ReactiveAvoidance::ReactiveAvoidance(const ReactiveParams& params) : params_(params) {
  params.validate();
}

Eigen::Vector3d ReactiveAvoidance::desiredOffset(
    const Eigen::Vector3d& p_est_W, const Eigen::Vector3d& v_est_W,
    const std::vector<SensedObstacle>& obstacles) const {
  // Predict from where the vehicle would be without the offset: predicting from the
  // displaced vehicle would see the threat already avoided and let the offset collapse.
  const Eigen::Vector3d p_n_W = p_est_W - offset_W_;
  const Eigen::Vector3d v_n_W = v_est_W - offset_v_W_;
  const double margin_m = kMarginFraction * params_.safety_radius_m;
  Eigen::Vector3d sum_W = Eigen::Vector3d::Zero();
  for (const SensedObstacle& obstacle : obstacles) {
    const Eigen::Vector3d r_W = p_n_W - obstacle.p_W;
    const Eigen::Vector3d w_W = v_n_W - obstacle.v_W;
    const double w2 = w_W.squaredNorm();
    // Closest approach beyond the horizon: not yet a threat. Measured at the horizon
    // instead, the separation would lie along the relative motion and push the vehicle
    // back along its path rather than aside.
    const double t_s = w2 > 0.0 ? std::max(-r_W.dot(w_W) / w2, 0.0) : 0.0;
    if (t_s > params_.horizon_s) continue;
    const Eigen::Vector3d s_W = r_W + t_s * w_W;
    const double target_m =
        params_.safety_radius_m + margin_m + obstacle.radius_m + params_.vehicle_radius_m;
    const double s2 = s_W.squaredNorm();
    if (!(s2 < target_m * target_m)) continue;
    // Keep the side the present offset has taken, so noise cannot flip a head-on dodge.
    Eigen::Vector3d side_W = s_W + offset_W_;
    if (!params_.vertical_dodge) side_W.z() = 0.0;
    const double side_m = side_W.norm();
    Eigen::Vector3d u_W = side_m > kDegenerate_m ? Eigen::Vector3d(side_W / side_m)
                                                 : perpendicular(w_W, params_.vertical_dodge);
    // |s - (s.u) u| <= |s| < target: a solution exists along any unit u.
    const auto magnitude = [&](const Eigen::Vector3d& u) {
      const double su = s_W.dot(u);
      return -su + std::sqrt(su * su - s2 + target_m * target_m);
    };
    if (offset_W_.norm() < kSideChosen_m) {
      // A new dodge. Near a collision course the sides cost about the same offset and noise
      // picks one, possibly ahead of the obstacle: a race the vehicle loses to anything
      // faster. So pass behind it (against its motion), and, knowing the static world, take
      // the side across the relative motion that stays clearest of it.
      const Eigen::Vector3d across_W = w_W.cross(u_W);
      const std::array<Eigen::Vector3d, 4> candidates = {
          u_W, -u_W, across_W.norm() > kDegenerate_m ? Eigen::Vector3d(across_W.normalized()) : u_W,
          across_W.norm() > kDegenerate_m ? Eigen::Vector3d(-across_W.normalized()) : -u_W};
      const int count = params_.vertical_dodge ? 4 : 2;
      const double obstacle_speed = obstacle.v_W.norm();
      const bool collision_course = s2 < 0.25 * target_m * target_m;
      const Eigen::Vector3d at_closest_W = p_n_W + t_s * v_n_W;
      double best = -std::numeric_limits<double>::infinity();
      Eigen::Vector3d chosen_W = u_W;
      for (int c = 0; c < count; ++c) {
        const Eigen::Vector3d& u = candidates[c];
        const bool ahead = obstacle_speed > 0.1 && u.dot(obstacle.v_W) > 0.3 * obstacle_speed;
        if (c > 0 && !collision_course && !params_.static_clearance) break;
        double score = 0.0;
        const Eigen::Vector3d displaced_W = at_closest_W + magnitude(u) * u;
        if (params_.static_clearance && displaced_W.allFinite()) {
          score = std::min(params_.static_clearance(displaced_W), 1e6);
        }
        if (collision_course && ahead) score -= 1e7;
        if (!collision_course && c > 0) score -= 1e-3;  // the natural side, all else equal
        if (score > best) best = score, chosen_W = u;
      }
      u_W = chosen_W;
    }
    // An absurd obstacle (a radius beyond any world) still asks for no more than the clamp.
    const double m = magnitude(u_W);
    sum_W += (std::isfinite(m) ? m : params_.max_offset_m) * u_W;
  }
  const double n = sum_W.norm();
  if (!std::isfinite(n)) return Eigen::Vector3d::Zero();  // inputs past any use; stay finite
  if (n > params_.max_offset_m) sum_W *= params_.max_offset_m / n;
  return sum_W;
}

void ReactiveAvoidance::follow(double dt_s) {
  const double a_max = params_.max_accel_mps2;
  const Eigen::Vector3d e_W = desired_W_ - offset_W_;
  const double e_m = e_W.norm();
  Eigen::Vector3d v_target_W = Eigen::Vector3d::Zero();
  if (e_m > 0.0) {
    // The fastest speed from which braking at a_max in steps of dt stops within e, and
    // no further than e in this step: no overshoot of a still target.
    const double braking = a_max * (std::sqrt(0.25 * dt_s * dt_s + 2.0 * e_m / a_max) - 0.5 * dt_s);
    const double speed = std::min({params_.max_speed_mps, braking, e_m / dt_s});
    v_target_W = e_W * (speed / e_m);
  }
  offset_a_W_ = (v_target_W - offset_v_W_) / dt_s;
  const double a = offset_a_W_.norm();
  if (a > a_max) offset_a_W_ *= a_max / a;
  offset_v_W_ += offset_a_W_ * dt_s;
  offset_W_ += offset_v_W_ * dt_s;
}

ReferencePoint ReactiveAvoidance::adjust(const ReferencePoint& global,
                                         const Eigen::Vector3d& p_est_W,
                                         const Eigen::Vector3d& v_est_W,
                                         const std::vector<SensedObstacle>& obstacles,
                                         double dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    throw std::invalid_argument("ReactiveAvoidance time step dt_s is " + std::to_string(dt_s) +
                                "; pass the elapsed time since the last adjust, > 0 seconds");
  }
  desired_W_ = desiredOffset(p_est_W, v_est_W, obstacles);
  if (!active_ && desired_W_.isZero(0.0)) return global;
  follow(dt_s);
  ReferencePoint ref = global;
  ref.p_W += offset_W_;
  ref.v_W += offset_v_W_;
  ref.a_W += offset_a_W_;
  // Back on the path: snap to exactly 0 after this step, whose acceleration stands.
  active_ = !(desired_W_.isZero(0.0) && offset_W_.norm() < kRestEpsilon &&
              offset_v_W_.norm() < kRestEpsilon);
  if (!active_) reset();
  return ref;
}

void ReactiveAvoidance::reset() {
  offset_W_.setZero();
  offset_v_W_.setZero();
  offset_a_W_.setZero();
  desired_W_.setZero();
  active_ = false;
}

}  // namespace uavsim::control
