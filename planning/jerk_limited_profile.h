#pragma once

#include <vector>

namespace uavsim::planning {

// One-dimensional motion s(t) made of phases of constant jerk, starting at s = 0 with a given
// speed and zero acceleration: the speed profile along a straight stretch of a path.
class JerkProfile {
 public:
  struct State {
    double s = 0.0;  // metres
    double v = 0.0;  // m/s
    double a = 0.0;  // m/s^2
    double j = 0.0;  // m/s^3
  };

  explicit JerkProfile(double v0_mps = 0.0);
  // Appends a phase; a zero or negative duration is ignored.
  void append(double duration_s, double jerk_mps3);

  double duration_s() const { return phase_start_s_.back(); }
  State end() const { return end_; }
  // Clamped to [0, duration]; past the end the motion continues at the end speed (a = j = 0).
  State sample(double t_s) const;

 private:
  static State advance(const State& x, double dt, double jerk);
  std::vector<double> phase_start_s_{0.0};
  std::vector<double> jerk_;
  std::vector<State> start_;  // state at the start of each phase
  State end_;
};

// The time-optimal change of speed from v0 to v1, each at zero acceleration, under
// |a| <= max_accel and |jerk| <= max_jerk: jerk at the limit until the acceleration reaches
// max_accel (or, for a small change, until half the change is done), the acceleration held,
// and the mirror image. Symmetric, so its distance is (v0 + v1) / 2 times its duration.
struct SpeedChange {
  double jerk_time_s = 0.0;   // each of the two jerk phases
  double accel_time_s = 0.0;  // the constant-acceleration phase between them
  double sign = 0.0;          // +1 speeding up, -1 slowing down, 0 no change
  double jerk_mps3 = 0.0;
  double duration_s() const { return 2.0 * jerk_time_s + accel_time_s; }
};
// Throws std::invalid_argument for negative speeds or non-positive limits.
SpeedChange speedChange(double v0_mps, double v1_mps, double max_accel_mps2, double max_jerk_mps3);
double speedChangeDistance_m(double v0_mps, double v1_mps, double max_accel_mps2,
                             double max_jerk_mps3);
void appendSpeedChange(JerkProfile& profile, const SpeedChange& change);

// The time-optimal motion over `length_m` from v_in to v_out (each at zero acceleration) under
// speed, acceleration and jerk limits: a speed change up to the highest reachable peak, a
// cruise, a speed change down. Requires speedChangeDistance_m(v_in, v_out) <= length_m (up to
// rounding) and both speeds <= max_speed; throws std::invalid_argument otherwise.
JerkProfile stretchProfile(double length_m, double v_in_mps, double v_out_mps, double max_speed_mps,
                           double max_accel_mps2, double max_jerk_mps3);

// The largest v <= v_cap such that a speed change between v and v_other fits in length_m.
double fastestSpeedWithin(double length_m, double v_other_mps, double v_cap_mps,
                          double max_accel_mps2, double max_jerk_mps3);

}  // namespace uavsim::planning
