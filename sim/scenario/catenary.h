#pragma once

#include <Eigen/Core>
#include <vector>

namespace uavsim::sim {

// A conductor hanging between two attachment points: z(u) = z_a + c (cosh((u - u0)/c)
// - cosh(u0/c)) along the horizontal distance u from `a_W`, with the catenary parameter
// c (horizontal tension over weight per length) chosen so that the curve sits `sag_m`
// below the straight chord at mid-span (measured vertically at u = L/2). sag 0 is the
// straight chord. Attachment points may differ in height.
class Catenary {
 public:
  // Throws std::invalid_argument for a negative or non-finite sag, or a sag on a span
  // with no horizontal extent.
  Catenary(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double sag_m);

  // The point at horizontal fraction s in [0, 1] of the span.
  Eigen::Vector3d point(double s) const;
  // Points along the span, consecutive ones at most max_chord_m apart; the first and
  // last are the attachment points exactly.
  std::vector<Eigen::Vector3d> polyline(double max_chord_m) const;
  // How many chords polyline(max_chord_m) makes, computed without making them (in
  // double: a very long span gives a large number, not an overflow).
  double segmentCount(double max_chord_m) const;
  // Height of the lowest point of the curve between the attachment points.
  double lowestZ_m() const;
  // Vertical distance from the chord to the curve at mid-span.
  double midSpanSag_m() const;
  double parameter_m() const { return c_m_; }  // infinite for a straight span

 private:
  Eigen::Vector3d a_W_, b_W_;
  double span_m_;  // horizontal distance a -> b
  double c_m_;
  double u0_m_;  // horizontal position of the lowest point of the full catenary
};

}  // namespace uavsim::sim
