#include "planning/require.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace uavsim::planning {
namespace {

std::string message(std::string_view owner, std::string_view name, const std::string& value,
                    const std::string& expected) {
  std::string m(owner);
  if (!m.empty()) m += ": ";
  m.append(name);
  return m + " is " + value + "; expected " + expected;
}

[[noreturn]] void fail(double value, std::string_view owner, std::string_view name,
                       const std::string& expected) {
  throw InvalidValue(owner, name, formatValues(&value, 1), expected);
}

}  // namespace

InvalidValue::InvalidValue(std::string_view owner, std::string_view name, std::string value,
                           std::string expected)
    : std::invalid_argument(message(owner, name, value, expected)),
      owner_(owner),
      name_(name),
      value_(std::move(value)),
      expected_(std::move(expected)) {}

std::string formatValues(const double* values, std::size_t count) {
  std::ostringstream out;
  out.precision(10);
  if (count != 1) out << '[';
  for (std::size_t i = 0; i < count; ++i) out << (i > 0 ? ", " : "") << values[i];
  if (count != 1) out << ']';
  return out.str();
}

double requireFinite(double value, std::string_view owner, std::string_view name) {
  if (!std::isfinite(value)) fail(value, owner, name, "a finite number");
  return value;
}

double requirePositive(double value, std::string_view owner, std::string_view name) {
  if (!(std::isfinite(value) && value > 0.0)) fail(value, owner, name, "a finite number > 0");
  return value;
}

double requireNonNegative(double value, std::string_view owner, std::string_view name) {
  if (!(std::isfinite(value) && value >= 0.0)) fail(value, owner, name, "a finite number >= 0");
  return value;
}

double requireInRange(double value, double lo, double hi, std::string_view owner,
                      std::string_view name, Ends ends) {
  const bool open_low = ends == Ends::kOpenLow || ends == Ends::kOpen;
  const bool open_high = ends == Ends::kOpenHigh || ends == Ends::kOpen;
  const bool inside = std::isfinite(value) && (open_low ? value > lo : value >= lo) &&
                      (open_high ? value < hi : value <= hi);
  if (!inside) {
    fail(value, owner, name,
         std::string("a number in ") + (open_low ? "(" : "[") + formatValues(&lo, 1) + ", " +
             formatValues(&hi, 1) + (open_high ? ")" : "]"));
  }
  return value;
}

}  // namespace uavsim::planning
