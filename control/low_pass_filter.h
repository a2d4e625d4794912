#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace uavsim::control {

// A second-order Butterworth low-pass of each component of a fixed-size vector: the bilinear
// transform of 1 / (s^2 / w^2 + sqrt(2) s / w + 1), the cut-off prewarped, so that the gain is
// 1 at DC and 1 / sqrt(2) at cutoff_hz for the sample time given. The coefficients follow the
// sample time of each update (computed again only when it changes); a cut-off above 0.45 of
// the sample rate is taken as 0.45 of it (the transform needs it below Nyquist).
template <int N>
class ButterworthLowPass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  explicit ButterworthLowPass(double cutoff_hz) : cutoff_hz_(cutoff_hz) { reset(Vector::Zero()); }

  // Steady at x: the output is x until the input moves.
  void reset(const Vector& x) { x1_ = x2_ = y1_ = y2_ = x; }

  const Vector& update(const Vector& x, double dt_s) {
    if (dt_s != dt_s_) coefficients(dt_s);
    const Vector y = b0_ * (x + 2.0 * x1_ + x2_) - a1_ * y1_ - a2_ * y2_;
    x2_ = x1_;
    x1_ = x;
    y2_ = y1_;
    y1_ = y;
    return y1_;
  }
  const Vector& value() const { return y1_; }
  double cutoff_hz() const { return cutoff_hz_; }

 private:
  void coefficients(double dt_s) {
    dt_s_ = dt_s;
    const double k = std::tan(std::numbers::pi * std::min(cutoff_hz_ * dt_s, 0.45));
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
    b0_ = k * k * norm;
    a1_ = 2.0 * (k * k - 1.0) * norm;
    a2_ = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
  }

  double cutoff_hz_;
  double dt_s_ = 0.0;
  double b0_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  Vector x1_, x2_, y1_, y2_;
};

}  // namespace uavsim::control
