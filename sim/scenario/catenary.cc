#include "sim/scenario/catenary.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace uavsim::sim {
namespace {

// The lowest point u0 for a catenary of parameter c through (0, 0) and (L, h):
// cosh((L-u0)/c) - cosh(u0/c) = h/c, solved in closed form with
// cosh a - cosh b = 2 sinh((a+b)/2) sinh((a-b)/2).
double lowestPoint(double c, double L, double h) {
  return L / 2.0 - c * std::asinh(h / (2.0 * c * std::sinh(L / (2.0 * c))));
}

// Height above the first attachment at horizontal distance u.
double height(double c, double u0, double u) {
  return c * (std::cosh((u - u0) / c) - std::cosh(u0 / c));
}

}  // namespace

Catenary::Catenary(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double sag_m)
    : a_W_(a_W), b_W_(b_W), span_m_((b_W - a_W).head<2>().norm()) {
  if (!(sag_m >= 0.0) || !std::isfinite(sag_m)) {
    throw std::invalid_argument("catenary sag must be a finite number >= 0");
  }
  c_m_ = std::numeric_limits<double>::infinity();
  u0_m_ = 0.0;
  if (sag_m == 0.0) return;
  if (span_m_ <= 0.0) {
    throw std::invalid_argument("a conductor with sag needs attachment points apart horizontally");
  }
  const double L = span_m_, h = b_W.z() - a_W.z();
  const auto sagFor = [&](double c) {
    const double u0 = lowestPoint(c, L, h);
    return h / 2.0 - height(c, u0, L / 2.0);
  };
  // The sag falls monotonically as c grows; bracket then bisect on log c.
  double lo = L * 1e-3, hi = L * L / (8.0 * sag_m) * 4.0 + L;
  while (sagFor(lo) < sag_m) lo /= 2.0;
  while (sagFor(hi) > sag_m) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = std::sqrt(lo * hi);
    (sagFor(mid) > sag_m ? lo : hi) = mid;
  }
  c_m_ = 0.5 * (lo + hi);
  u0_m_ = lowestPoint(c_m_, L, h);
}

Eigen::Vector3d Catenary::point(double s) const {
  if (s <= 0.0) return a_W_;
  if (s >= 1.0) return b_W_;
  Eigen::Vector3d p_W = a_W_ + s * (b_W_ - a_W_);  // chord
  if (std::isfinite(c_m_)) p_W.z() = a_W_.z() + height(c_m_, u0_m_, s * span_m_);
  return p_W;
}

double Catenary::segmentCount(double max_chord_m) const {
  // The steepest slope is at an end; chords of horizontal step du are at most
  // du * sqrt(1 + slope^2) long.
  double slope = 0.0;
  if (std::isfinite(c_m_)) {
    slope =
        std::max(std::abs(std::sinh(-u0_m_ / c_m_)), std::abs(std::sinh((span_m_ - u0_m_) / c_m_)));
  }
  const double length_bound =
      std::max(span_m_ * std::sqrt(1.0 + slope * slope), (b_W_ - a_W_).norm());
  return std::max(1.0, std::ceil(length_bound / max_chord_m));
}

double Catenary::lowestZ_m() const {
  double z = std::min(a_W_.z(), b_W_.z());
  if (std::isfinite(c_m_) && u0_m_ > 0.0 && u0_m_ < span_m_)
    z = std::min(z, point(u0_m_ / span_m_).z());
  return z;
}

std::vector<Eigen::Vector3d> Catenary::polyline(double max_chord_m) const {
  const int segments = static_cast<int>(segmentCount(max_chord_m));
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k) points.push_back(point(static_cast<double>(k) / segments));
  return points;
}

double Catenary::midSpanSag_m() const { return 0.5 * (a_W_.z() + b_W_.z()) - point(0.5).z(); }

}  // namespace uavsim::sim
