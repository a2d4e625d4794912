#include "sim/report/svg_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace uavsim::sim {

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string formatNumber(double value, int significant) {
  if (!std::isfinite(value)) return std::isnan(value) ? "NaN" : (value > 0 ? "inf" : "-inf");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  std::string s = buffer;
  if (s == "-0") s = "0";
  return s;
}

std::string formatTick(double value, double step) {
  // Enough decimals to show the step, none beyond.
  int decimals = 0;
  if (step > 0 && std::isfinite(step)) {
    decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    // A step of 2.5 or 0.25 needs one more decimal than its power of ten.
    const double scaled = step * std::pow(10.0, decimals);
    if (std::fabs(scaled - std::round(scaled)) > 1e-6) ++decimals;
  }
  if (std::fabs(value) < 1e-9 * std::max(1.0, step)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", std::min(decimals, 12), value);
  std::string s = buffer;
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

double niceStep(double lo, double hi, int approx_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi) || approx_count < 1) {
    throw std::invalid_argument("niceTicks: need finite lo < hi and at least one tick, got [" +
                                formatNumber(lo) + ", " + formatNumber(hi) + "] and " +
                                std::to_string(approx_count));
  }
  const double raw = (hi - lo) / approx_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  // Round the raw step to the nearest of 1, 2, 5, 10 (geometric midpoints).
  double nice = 10;
  if (fraction < 1.4142) {
    nice = 1;
  } else if (fraction < 3.1623) {
    nice = 2;
  } else if (fraction < 7.0711) {
    nice = 5;
  }
  return nice * magnitude;
}

std::vector<double> niceTicks(double lo, double hi, int approx_count) {
  const double step = niceStep(lo, hi, approx_count);
  std::vector<double> ticks;
  const double slack = 1e-9 * step;
  for (double k = std::ceil((lo - slack) / step); k * step <= hi + slack; k += 1) {
    const double t = k * step;
    ticks.push_back(std::fabs(t) < slack ? 0.0 : t);
  }
  return ticks;
}

LinearScale::LinearScale(double domain_lo, double domain_hi, double range_lo, double range_hi)
    : domain_lo_(domain_lo), domain_hi_(domain_hi), range_lo_(range_lo), range_hi_(range_hi) {
  if (!std::isfinite(domain_lo) || !std::isfinite(domain_hi) || !(domain_lo < domain_hi)) {
    throw std::invalid_argument("LinearScale: the domain must be finite with lo < hi, got [" +
                                formatNumber(domain_lo) + ", " + formatNumber(domain_hi) + "]");
  }
  if (!std::isfinite(range_lo) || !std::isfinite(range_hi) || range_lo == range_hi) {
    throw std::invalid_argument("LinearScale: the range must be finite and not empty, got [" +
                                formatNumber(range_lo) + ", " + formatNumber(range_hi) + "]");
  }
  gain_ = (range_hi - range_lo) / (domain_hi - domain_lo);
}

}  // namespace uavsim::sim
