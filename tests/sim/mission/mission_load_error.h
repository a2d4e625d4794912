#pragma once

#include <string>

#include "sim/mission/mission_geometry.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim::mission_load_error {

// The message of the LoadError that loading `file` as a mission throws; "" when none.
inline std::string loadError(const std::string& file) {
  try {
    loadMission(file);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

}  // namespace uavsim::sim::mission_load_error
