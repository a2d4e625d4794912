#include "sim/tune/tune_parameter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at = text.find(separator); at != std::string::npos;
       at = text.find(separator, start)) {
    parts.push_back(text.substr(start, at - start));
    start = at + 1;
  }
  parts.push_back(text.substr(start));
  return parts;
}

}  // namespace

std::string TuneParameter::name() const {
  std::string joined;
  for (const std::string& key : keys) joined += (joined.empty() ? "" : ",") + key;
  return joined;
}

double TuneParameter::value(double u) const {
  const double v = log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
  return std::clamp(v, lo, hi);
}

double TuneParameter::unit(double v) const {
  const double u = log ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
  return std::clamp(u, 0.0, 1.0);
}

TuneParameter parseTuneParameter(const std::string& text) {
  TuneParameter p;
  p.text = "--param " + text;
  const auto fail = [&](const std::string& why) { throw LoadError(p.text, 0, 0, why); };
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    fail(
        "expected KEY=LO:HI or KEY=LO:HI:log (a --set path and its bounds), e.g. "
        "--param controller.position.kp.0=1:20:log");
  }
  for (const std::string& key : split(text.substr(0, equals), ',')) {
    if (key.empty()) fail("expected a --set path before '=' (keys separated by ',')");
    if (std::find(p.keys.begin(), p.keys.end(), key) != p.keys.end()) {
      fail("names " + key + " twice");
    }
    p.keys.push_back(key);
  }
  const std::vector<std::string> fields = split(text.substr(equals + 1), ':');
  if (fields.size() < 2 || fields.size() > 3) {
    fail("expected the bounds as LO:HI or LO:HI:log after '=', got '" + text.substr(equals + 1) +
         "'");
  }
  const auto number = [&](const std::string& field, const char* which) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || ec != std::errc() || end != field.data() + field.size() ||
        !std::isfinite(v)) {
      fail(std::string("expected a finite number as ") + which + ", got '" + field + "'");
    }
    return v;
  };
  p.lo = number(fields[0], "LO");
  p.hi = number(fields[1], "HI");
  if (fields.size() == 3) {
    if (fields[2] != "log")
      fail("expected 'log' as the scale after LO:HI, got '" + fields[2] + "'");
    p.log = true;
  }
  if (!(p.lo < p.hi)) {
    fail("expected LO < HI, got LO " + fields[0] + " and HI " + fields[1]);
  }
  if (p.log && !(p.lo > 0.0)) {
    fail("a log scale needs LO > 0, got LO " + fields[0] + "; use LO:HI for a linear scale");
  }
  return p;
}

}  // namespace uavsim::sim
