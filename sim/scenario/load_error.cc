#include "sim/scenario/load_error.h"

#include <sstream>

namespace uavsim::sim {
namespace {

std::string locate(const std::string& file, int line, int column, const std::string& message) {
  std::ostringstream out;  // not operator+: GCC 12 -O3 warns falsely (-Wrestrict)
  out << file;
  if (line > 0) {
    out << ':' << line;
    if (column > 0) out << ':' << column;
  }
  out << ": error: " << message;
  return out.str();
}

}  // namespace

LoadError::LoadError(const std::string& file, int line, int column, const std::string& message)
    : std::runtime_error(locate(file, line, column, message)) {}

}  // namespace uavsim::sim
