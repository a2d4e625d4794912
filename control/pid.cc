#include "control/pid.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/require.h"

namespace uavsim::control {
Pid::Pid(const PidGains& gains) : gains_(gains) {
  requireNonNegative(gains.kp, "PID", "kp");
  requireNonNegative(gains.ki, "PID", "ki");
  requireNonNegative(gains.kd, "PID", "kd");
  requireNonNegative(gains.integral_limit, "PID", "integral_limit");
  requireNonNegative(gains.output_limit, "PID", "output_limit");
  requireCutoff_hz(gains.derivative_cutoff_hz, "PID", "derivative_cutoff_hz");
  tau_s_ = 1.0 / (2.0 * std::numbers::pi * gains.derivative_cutoff_hz);  // 0 for infinity
}

double Pid::update(double setpoint, double measurement, double dt_s) {
  requirePositive(dt_s, "PID", "the time step dt_s since the last update");
  if (has_previous_) {
    const double raw_rate = (measurement - previous_measurement_) / dt_s;
    const double alpha = dt_s / (tau_s_ + dt_s);
    filtered_rate_ += alpha * (raw_rate - filtered_rate_);
  }
  previous_measurement_ = measurement;
  has_previous_ = true;
  return step(setpoint - measurement, -gains_.kd * filtered_rate_, dt_s, IntegralBound{});
}

double Pid::updateWithRate(double setpoint, double measurement, double setpoint_rate,
                           double measured_rate, double dt_s) {
  return updateWithRate(setpoint, measurement, setpoint_rate, measured_rate, dt_s, IntegralBound{});
}

double Pid::updateWithRate(double setpoint, double measurement, double setpoint_rate,
                           double measured_rate, double dt_s, const IntegralBound& bound) {
  requirePositive(dt_s, "PID", "the time step dt_s since the last update");
  // Keep the filter's memory current so a later update() does not see a jump.
  previous_measurement_ = measurement;
  has_previous_ = true;
  filtered_rate_ = measured_rate;
  return step(setpoint - measurement, gains_.kd * (setpoint_rate - measured_rate), dt_s, bound);
}

double Pid::step(double error, double derivative_term, double dt_s, const IntegralBound& bound) {
  p_term_ = gains_.kp * error;
  d_term_ = derivative_term;
  const double limit = gains_.output_limit;
  const double before = p_term_ + i_term_ + d_term_;
  const double increment = gains_.ki * error * dt_s;
  // Conditional integration: while the output is clamped, only integrate out of it.
  const bool deeper = (before >= limit && increment > 0.0) || (before <= -limit && increment < 0.0);
  if (!deeper && !bound.hold) {
    i_term_ = std::clamp(i_term_ + increment, -gains_.integral_limit, gains_.integral_limit);
  }
  i_term_ = std::clamp(i_term_, bound.lower, bound.upper);
  const double sum = p_term_ + i_term_ + d_term_;
  saturated_ = std::abs(sum) > limit;
  return std::clamp(sum, -limit, limit);
}

void Pid::takeIntegralFrom(const Pid& other) {
  i_term_ = std::clamp(other.i_term_, -gains_.integral_limit, gains_.integral_limit);
}

void Pid::reset() {
  i_term_ = 0.0;
  p_term_ = 0.0;
  d_term_ = 0.0;
  filtered_rate_ = 0.0;
  previous_measurement_ = 0.0;
  has_previous_ = false;
  saturated_ = false;
}

}  // namespace uavsim::control
