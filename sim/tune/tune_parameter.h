#pragma once

#include <string>
#include <vector>

namespace uavsim::sim {

// One `--param KEY=LO:HI[:log]` of `uavsim tune`: a scalar of the scenario by its --set path
// (or several, `KEY,KEY=...`, that take one value: the x and y gains of a symmetric vehicle),
// bounded to [lo, hi], searched on a linear or a logarithmic scale. The optimiser sees every
// parameter as a unit coordinate u in [0, 1].
struct TuneParameter {
  std::vector<std::string> keys;
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  std::string text;  // as written, `--param ...`, for messages

  // The joined keys, as tune.json and the report name the parameter.
  std::string name() const;
  // lo + u (hi - lo), or lo (hi / lo)^u on the log scale; clamped into [lo, hi].
  double value(double u) const;
  // The inverse of value(), clamped into [0, 1].
  double unit(double value) const;
};

// Parses the argument of --param (without the flag). Throws LoadError located at the --param
// for a missing '=', an empty or repeated key, bounds that are not finite numbers, lo >= hi, a
// scale other than `log`, and a log scale with lo <= 0.
TuneParameter parseTuneParameter(const std::string& text);

}  // namespace uavsim::sim
