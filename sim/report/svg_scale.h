#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace uavsim::sim {

// Escapes &, <, >, " and ' so any text is safe in HTML or SVG, as element text or as a
// quoted attribute value. Every string that comes from a scenario or a world goes
// through this before it reaches a report.
std::string escapeXml(std::string_view text);

// Formats a number for people: `significant` significant digits, no trailing zeros, no
// "-0".
std::string formatNumber(double value, int significant = 4);

// Formats an axis tick so that neighbouring ticks `step` apart read differently and
// alike (0.02, 0.04, ... rather than 0.02, 0.04000001).
std::string formatTick(double value, double step);

// "Nice" tick positions (1, 2 or 5 times a power of ten apart) covering [lo, hi], about
// `approx_count` of them, all within [lo, hi]. Throws std::invalid_argument unless lo
// and hi are finite, lo < hi and approx_count >= 1.
std::vector<double> niceTicks(double lo, double hi, int approx_count);

// The tick spacing niceTicks() uses for the same arguments.
double niceStep(double lo, double hi, int approx_count);

// A linear map from a data interval (the domain) to a pixel interval (the range). The
// range may run backwards (SVG's y grows downwards).
class LinearScale {
 public:
  // Throws std::invalid_argument unless every bound is finite, domain_lo < domain_hi
  // and the range is not empty.
  LinearScale(double domain_lo, double domain_hi, double range_lo, double range_hi);

  double operator()(double value) const { return range_lo_ + (value - domain_lo_) * gain_; }
  double invert(double pixel) const { return domain_lo_ + (pixel - range_lo_) / gain_; }

  double domainLo() const { return domain_lo_; }
  double domainHi() const { return domain_hi_; }
  double rangeLo() const { return range_lo_; }
  double rangeHi() const { return range_hi_; }
  // Pixels per data unit, signed.
  double gain() const { return gain_; }

 private:
  double domain_lo_, domain_hi_, range_lo_, range_hi_, gain_;
};

}  // namespace uavsim::sim
