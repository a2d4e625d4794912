#include "planning/jerk_limited_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace uavsim::planning {

JerkProfile::JerkProfile(double v0_mps) { end_.v = v0_mps; }

JerkProfile::State JerkProfile::advance(const State& x, double dt, double jerk) {
  State y;
  y.s = x.s + dt * (x.v + dt * (x.a / 2.0 + dt * jerk / 6.0));
  y.v = x.v + dt * (x.a + dt * jerk / 2.0);
  y.a = x.a + dt * jerk;
  y.j = jerk;
  return y;
}

void JerkProfile::append(double duration_s, double jerk_mps3) {
  if (!(duration_s > 0.0)) return;
  start_.push_back(end_);
  jerk_.push_back(jerk_mps3);
  end_ = advance(end_, duration_s, jerk_mps3);
  end_.j = 0.0;
  phase_start_s_.push_back(phase_start_s_.back() + duration_s);
}

JerkProfile::State JerkProfile::sample(double t_s) const {
  if (jerk_.empty() || t_s <= 0.0) {
    State x = jerk_.empty() ? end_ : start_.front();
    if (!jerk_.empty()) x.j = jerk_.front();
    if (jerk_.empty() && t_s > 0.0) x.s += x.v * t_s;
    return x;
  }
  if (t_s >= duration_s()) {
    State x = end_;
    x.s += x.v * (t_s - duration_s());
    return x;
  }
  const auto it = std::upper_bound(phase_start_s_.begin(), phase_start_s_.end(), t_s);
  const size_t k = static_cast<size_t>(it - phase_start_s_.begin()) - 1;
  return advance(start_[k], t_s - phase_start_s_[k], jerk_[k]);
}

namespace {
void requireLimits(double a, double j) {
  if (!(a > 0.0) || !(j > 0.0) || !std::isfinite(a) || !std::isfinite(j)) {
    throw std::invalid_argument(
        "speed profile: acceleration and jerk limits must be finite and > 0");
  }
}
}  // namespace

SpeedChange speedChange(double v0, double v1, double a_max, double j_max) {
  requireLimits(a_max, j_max);
  if (!(v0 >= 0.0) || !(v1 >= 0.0)) {
    throw std::invalid_argument("speedChange: speeds must be >= 0");
  }
  SpeedChange c;
  const double dv = std::abs(v1 - v0);
  if (dv == 0.0) return c;
  c.sign = v1 > v0 ? 1.0 : -1.0;
  c.jerk_mps3 = j_max;
  if (dv >= a_max * a_max / j_max) {
    c.jerk_time_s = a_max / j_max;
    c.accel_time_s = dv / a_max - a_max / j_max;
  } else {
    c.jerk_time_s = std::sqrt(dv / j_max);
  }
  return c;
}

double speedChangeDistance_m(double v0, double v1, double a_max, double j_max) {
  return 0.5 * (v0 + v1) * speedChange(v0, v1, a_max, j_max).duration_s();
}

void appendSpeedChange(JerkProfile& profile, const SpeedChange& c) {
  profile.append(c.jerk_time_s, c.sign * c.jerk_mps3);
  profile.append(c.accel_time_s, 0.0);
  profile.append(c.jerk_time_s, -c.sign * c.jerk_mps3);
}

double fastestSpeedWithin(double length_m, double v_other, double v_cap, double a_max,
                          double j_max) {
  if (v_cap <= v_other || speedChangeDistance_m(v_cap, v_other, a_max, j_max) <= length_m) {
    return v_cap;
  }
  double lo = v_other, hi = v_cap;  // lo fits, hi does not
  for (int i = 0; i < 100 && hi - lo > 1e-12 * (1.0 + hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (speedChangeDistance_m(mid, v_other, a_max, j_max) <= length_m ? lo : hi) = mid;
  }
  return lo;
}

JerkProfile stretchProfile(double length_m, double v_in, double v_out, double v_max, double a_max,
                           double j_max) {
  requireLimits(a_max, j_max);
  if (!(length_m >= 0.0) || !std::isfinite(length_m) || !(v_max > 0.0)) {
    throw std::invalid_argument("stretchProfile: length must be >= 0 and max_speed > 0");
  }
  const double tol = 1e-9 * (1.0 + length_m);
  if (v_in > v_max * (1 + 1e-12) || v_out > v_max * (1 + 1e-12) ||
      speedChangeDistance_m(v_in, v_out, a_max, j_max) > length_m + tol) {
    throw std::invalid_argument("stretchProfile: the end speeds cannot be joined in this length");
  }
  const auto needed = [&](double v) {
    return speedChangeDistance_m(v_in, v, a_max, j_max) +
           speedChangeDistance_m(v, v_out, a_max, j_max);
  };
  // The highest peak whose two speed changes fit (needed() grows with v above both ends).
  double peak = std::max(v_in, v_out);
  if (needed(v_max) <= length_m) {
    peak = v_max;
  } else {
    double lo = peak, hi = v_max;
    for (int i = 0; i < 200 && hi - lo > 1e-13 * (1.0 + hi); ++i) {
      const double mid = 0.5 * (lo + hi);
      (needed(mid) <= length_m ? lo : hi) = mid;
    }
    peak = lo;
  }
  JerkProfile p(v_in);
  appendSpeedChange(p, speedChange(v_in, peak, a_max, j_max));
  const double cruise = length_m - needed(peak);
  if (peak > 0.0) p.append(std::max(0.0, cruise) / peak, 0.0);
  appendSpeedChange(p, speedChange(peak, v_out, a_max, j_max));
  return p;
}

}  // namespace uavsim::planning
