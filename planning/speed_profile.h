#pragma once

namespace uavsim::planning {

// Rest-to-rest motion along a path of length L with a raised-cosine acceleration
// pulse at each end: acceleration, and so thrust, starts and ends at zero (bounded
// jerk) instead of stepping as in a trapezoid. The peak speed is the largest that
// keeps speed <= max_speed, |acceleration| <= max_accel and |jerk| <= max_jerk.
class SmoothSpeedProfile {
 public:
  struct Sample {
    double s_m;     // distance along the path
    double v_mps;   // ds/dt
    double a_mps2;  // d2s/dt2
  };

  // Throws std::invalid_argument for a negative length or non-positive limits.
  SmoothSpeedProfile(double length_m, double max_speed_mps, double max_accel_mps2,
                     double max_jerk_mps3);

  Sample sample(double t_s) const;  // clamped to [0, duration]
  double duration_s() const { return 2.0 * ramp_s_ + cruise_s_; }
  double length_m() const { return length_m_; }
  double peakSpeed_mps() const { return peak_speed_mps_; }
  double peakAccel_mps2() const;
  double peakJerk_mps3() const;

 private:
  Sample ramp(double t_s) const;  // the acceleration pulse, 0 <= t <= ramp_s_

  double length_m_;
  double peak_speed_mps_ = 0.0;
  double ramp_s_ = 0.0;    // duration of each acceleration pulse
  double cruise_s_ = 0.0;  // duration at peak speed
};

}  // namespace uavsim::planning
