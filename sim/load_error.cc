#include "sim/load_error.h"

namespace uavsim::sim {
namespace {

std::string locate(const std::string& file, int line, int column, const std::string& message) {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out + ": error: " + message;
}

}  // namespace

LoadError::LoadError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(locate(file, line, column, message)) {}

LoadError::LoadError(const std::string& message) : std::runtime_error("error: " + message) {}

}  // namespace uavsim::sim
