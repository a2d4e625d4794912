#pragma once

#include <stdexcept>
#include <string>

namespace uavsim::sim {

// A problem with the user's input (file, key, value or command line). Its what() is
// the located message `FILE:LINE:COL: error: MESSAGE` that the CLI prints before it
// exits with code 2.
class LoadError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 leaves them out of the message. `file` may also
  // name a command-line argument (`--set sim.seed=x`) when that is where the error is.
  LoadError(const std::string& file, int line, int column, const std::string& message);
};

}  // namespace uavsim::sim
