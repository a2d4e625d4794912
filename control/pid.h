#pragma once

#include "control/pid_options.h"

namespace uavsim::control {

// Bounds on the integral term for one update, on top of the gains' +-integral_limit (a caller
// whose headroom changes from step to step: the cascade's tilt and thrust budget). lower <= 0 <=
// upper; hold stops the integration (the actuator is at a limit the PID's clamp does not see).
struct IntegralBound {
  double lower = -1e300;
  double upper = 1e300;
  bool hold = false;
};

// A scalar PID with anti-windup and derivative on the measurement.
//
//   u = clamp(P + I + D, -output_limit, output_limit)
//   P = kp * e,  e = setpoint - measurement
//   I = clamp(I + ki * e * dt, -integral_limit, integral_limit), not integrated
//       while the output is clamped and e would drive it further into the clamp
//   D = -kd * filtered d(measurement)/dt              (update)
//   D =  kd * (setpoint_rate - measured_rate)         (updateWithRate)
//
// The derivative acts on the measurement, not the error, so a setpoint step does
// not kick the output. Its filter is the backward-Euler discretisation of
// H(s) = s / (tau s + 1), tau = 1 / (2 pi derivative_cutoff_hz):
//
//   d_k = (tau * d_{k-1} + (y_k - y_{k-1})) / (tau + dt)
//       = d_{k-1} + alpha * ((y_k - y_{k-1}) / dt - d_{k-1}),  alpha = dt / (tau + dt)
//
// which is stable and free of overshoot for every dt > 0 (alpha in (0, 1]). The first
// update after construction or reset() has no previous measurement and takes d = 0.
class Pid {
 public:
  // Throws InvalidValue (core/require.h) naming the field unless gains and limits are finite
  // and >= 0 and the cut-off is > 0 (it may be +infinity).
  explicit Pid(const PidGains& gains);

  // One step of dt_s > 0 seconds, derivative from the filtered measurement.
  double update(double setpoint, double measurement, double dt_s);

  // One step whose derivative term uses rates the caller has (a velocity from the
  // estimator, a body rate from the gyro) instead of differentiating.
  double updateWithRate(double setpoint, double measurement, double setpoint_rate,
                        double measured_rate, double dt_s);
  // The same, the integral also kept within `bound` (an integral already outside it is
  // brought back inside).
  double updateWithRate(double setpoint, double measurement, double setpoint_rate,
                        double measured_rate, double dt_s, const IntegralBound& bound);

  // Forgets the integral, the derivative filter and the previous measurement.
  void reset();
  // Takes over another PID's integral term (clamped to this one's limit): a gain schedule that
  // switches PIDs without a bump.
  void takeIntegralFrom(const Pid& other);

  const PidGains& gains() const { return gains_; }
  // The terms of the last update, before the output clamp (for logs and tests).
  double proportionalTerm() const { return p_term_; }
  double integralTerm() const { return i_term_; }
  double derivativeTerm() const { return d_term_; }
  // Whether the last output was clamped to +-output_limit.
  bool saturated() const { return saturated_; }

 private:
  double step(double error, double derivative_term, double dt_s, const IntegralBound& bound);

  PidGains gains_;
  double tau_s_;  // derivative filter time constant
  double i_term_ = 0.0;
  double p_term_ = 0.0;
  double d_term_ = 0.0;
  double filtered_rate_ = 0.0;  // filtered d(measurement)/dt
  double previous_measurement_ = 0.0;
  bool has_previous_ = false;
  bool saturated_ = false;
};

}  // namespace uavsim::control
