#pragma once

#include <string>

namespace uavsim::sim {

// Where a scenario value was written, so that a check made after loading (the mission's
// geometry against the world) can still report it as a located load error.
struct KeyLocation {
  std::string file;  // the file, or "--set KEY=VALUE" for a value given on the command line
  int line = 0;      // 1-based; 0 when unknown (an absent key)
  int column = 0;
  std::string path;    // the dotted key, e.g. scenario.mission.start
  std::string suffix;  // appended to the message: " (applied to FILE)" for --set values

  // Throws LoadError `FILE:LINE:COL: error: PATH: MESSAGE`.
  [[noreturn]] void fail(const std::string& message) const;
};

}  // namespace uavsim::sim
