#pragma once

#include <string>

namespace uavsim::sim {

// One `--set KEY=VALUE`. The key is a dotted path below the document's top-level
// section (`sim.seed`, `disturbances.wind.mean.0`); a leading `scenario.` is accepted.
struct Override {
  std::string key;
  std::string value;
  // How the user wrote it, when not as `--set KEY=VALUE` (an option the command turns into
  // one, such as `--time-limit 5`): errors name this instead.
  std::string origin = {};
};

// Parses `KEY=VALUE`; throws LoadError when there is no '=' or the key is empty.
Override parseOverride(const std::string& text);

}  // namespace uavsim::sim
