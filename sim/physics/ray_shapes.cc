#include "sim/physics/ray_shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavsim::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The parameters (t on the ray segment [0, L], s on [0, 1] along a -> b) of the closest points
// of the segment o + t d and the segment a + s (b - a) (Ericson, Real-Time Collision Detection,
// 5.1.9).
void closestParameters(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L,
                       const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& t, double& s) {
  const Eigen::Vector3d e = b - a;
  const Eigen::Vector3d r = o - a;
  const double ee = e.squaredNorm();
  const double de = d.dot(e);
  const double dr = d.dot(r);
  const double er = e.dot(r);
  if (ee < 1e-18) {
    s = 0.0;
    t = std::clamp(-dr, 0.0, L);
    return;
  }
  const double denom = ee - de * de;  // d is unit: |d|^2 |e|^2 - (d.e)^2
  t = denom > 1e-15 ? std::clamp((de * er - dr * ee) / denom, 0.0, L) : 0.0;
  s = (t * de + er) / ee;
  if (s < 0.0) {
    s = 0.0;
    t = std::clamp(-dr, 0.0, L);
  } else if (s > 1.0) {
    s = 1.0;
    t = std::clamp(de - dr, 0.0, L);
  }
}

// The interval [t0, t1] of the ray inside the slab lo <= o + t d <= hi of one axis; false when
// the ray runs parallel to it outside.
bool slab(double o, double d, double lo, double hi, double& t0, double& t1) {
  if (d == 0.0) return o >= lo && o <= hi;
  double a = (lo - o) / d;
  double b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  t0 = std::max(t0, a);
  t1 = std::min(t1, b);
  return true;
}

double entryOf(double t0, double t1) {
  if (t0 > t1 || t1 < 0.0) return kInf;
  return std::max(t0, 0.0);
}

}  // namespace

double raySphereEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                      double r) {
  const Eigen::Vector3d m = o - c;
  const double c2 = m.squaredNorm() - r * r;
  if (c2 <= 0.0) return 0.0;
  const double b = m.dot(d);
  const double disc = b * b - c2;
  if (b > 0.0 || disc < 0.0) return kInf;
  return -b - std::sqrt(disc);
}

double rayBoxEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                   const Eigen::Vector3d& half) {
  double t0 = -kInf;
  double t1 = kInf;
  for (int k = 0; k < 3; ++k) {
    if (!slab(o[k], d[k], -half[k], half[k], t0, t1)) return kInf;
  }
  return entryOf(t0, t1);
}

double rayCylinderEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  double t0 = -kInf;
  double t1 = kInf;
  if (!slab(o.z(), d.z(), -h, h, t0, t1)) return kInf;
  const double A = d.x() * d.x() + d.y() * d.y();
  const double B = o.x() * d.x() + o.y() * d.y();
  const double C = o.x() * o.x() + o.y() * o.y() - r * r;
  if (A == 0.0) {
    if (C > 0.0) return kInf;
  } else {
    const double disc = B * B - A * C;
    if (disc < 0.0) return kInf;
    const double s = std::sqrt(disc);
    t0 = std::max(t0, (-B - s) / A);
    t1 = std::min(t1, (-B + s) / A);
  }
  return entryOf(t0, t1);
}

double rayCapsuleEntry(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double r) {
  const Eigen::Vector3d e = b - a;
  const double h = e.norm();
  const double rr = r * r;
  {
    const double s = h > 0.0 ? std::clamp((o - a).dot(e) / (h * h), 0.0, 1.0) : 0.0;
    if ((o - (a + s * e)).squaredNorm() <= rr) return 0.0;
  }
  double best = kInf;
  if (h > 0.0) {
    const Eigen::Vector3d u = e / h;
    const Eigen::Vector3d w = o - a;
    const Eigen::Vector3d dp = d - d.dot(u) * u;
    const Eigen::Vector3d wp = w - w.dot(u) * u;
    const double A = dp.squaredNorm();
    const double B = 2.0 * wp.dot(dp);
    const double C = wp.squaredNorm() - rr;
    const double disc = B * B - 4.0 * A * C;
    if (A > 1e-18 && disc >= 0.0) {
      const double t = (-B - std::sqrt(disc)) / (2.0 * A);
      const double axial = (w + t * d).dot(u);
      if (t >= 0.0 && axial >= 0.0 && axial <= h) best = t;
    }
  }
  for (const Eigen::Vector3d* c : {&a, &b}) {
    const Eigen::Vector3d m = o - *c;
    const double md = m.dot(d);
    const double disc = md * md - (m.squaredNorm() - rr);
    if (disc < 0.0) continue;
    const double t = -md - std::sqrt(disc);
    if (t >= 0.0) best = std::min(best, t);
  }
  return best;
}

double beamWireRange(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L,
                     const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r,
                     double divergence_rad, double min_return_fraction) {
  // However the beam meets the wire, it must cover enough of the footprint to return.
  const auto covers = [&](double t) { return r >= min_return_fraction * 0.5 * divergence_rad * t; };
  double t = 0.0;
  double s = 0.0;
  closestParameters(o, d, L, a, b, t, s);
  const double footprint_m = 0.5 * divergence_rad * t;
  const double miss_m = (o + t * d - (a + s * (b - a))).norm();
  // Most beams pass far from the conductor: neither can the axis enter it within L (that needs
  // the closest approach within r) nor does it cross the footprint. The margin keeps the grazing
  // cases for the exact tests below.
  if (miss_m > (r + footprint_m) * (1.0 + 1e-9) + 1e-12) return kInf;
  const double axis = rayCapsuleEntry(o, d, a, b, r);
  if (axis <= L) return covers(axis) ? axis : kInf;
  if (divergence_rad <= 0.0) return kInf;
  // Crosses the footprint and covers enough of it to return the pulse.
  if (miss_m <= r + footprint_m && covers(t)) return t;
  return kInf;
}

double beamWireReach_m(double r, double divergence_rad, double min_return_fraction) {
  return r + (divergence_rad > 0.0 ? r / min_return_fraction : 0.0);
}

}  // namespace uavsim::sim
