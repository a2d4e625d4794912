#pragma once

// The validation family of every library (the standard library only, header-only): control/,
// planning/ and the simulator's rooms throw the one InvalidValue, which the scenario loader
// relocates to the file, line and key that set the value.

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace uavsim {

// A value a library refuses. what() is "OWNER: NAME is VALUE; expected EXPECTED"; `name` is the
// value as its owner spells it (a field of its parameters: "sigma_m", "attitude.kp[2]"), so that
// the simulator's scenario loader can relocate the error to the file, line and key that set it.
class InvalidValue : public std::invalid_argument {
 public:
  InvalidValue(std::string_view owner, std::string_view name, std::string value,
               std::string expected)
      : std::invalid_argument(message(owner, name, value, expected)),
        owner_(owner),
        name_(name),
        value_(std::move(value)),
        expected_(std::move(expected)) {}
  const std::string& owner() const noexcept { return owner_; }
  const std::string& name() const noexcept { return name_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& expected() const noexcept { return expected_; }

 private:
  static std::string message(std::string_view owner, std::string_view name,
                             const std::string& value, const std::string& expected) {
    std::string m(owner);
    if (!m.empty()) m += ": ";
    m.append(name);
    return m + " is " + value + "; expected " + expected;
  }

  std::string owner_, name_, value_, expected_;
};

// Which ends of an interval belong to it.
enum class Ends { kClosed, kOpenLow, kOpenHigh, kOpen };

// The text of `count` numbers, "[a, b, c]" (one: "a"), as the errors print them.
inline std::string formatValues(const double* values, std::size_t count) {
  std::ostringstream out;
  out.precision(10);
  if (count != 1) out << '[';
  for (std::size_t i = 0; i < count; ++i) out << (i > 0 ? ", " : "") << values[i];
  if (count != 1) out << ']';
  return out.str();
}

namespace require_detail {
[[noreturn]] inline void fail(double value, std::string_view owner, std::string_view name,
                              const std::string& expected) {
  throw InvalidValue(owner, name, formatValues(&value, 1), expected);
}
}  // namespace require_detail

// Each returns `value` when it is what the name says, and throws InvalidValue otherwise.
inline double requireFinite(double value, std::string_view owner, std::string_view name) {
  if (!std::isfinite(value)) require_detail::fail(value, owner, name, "a finite number");
  return value;
}

inline double requirePositive(double value, std::string_view owner, std::string_view name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    require_detail::fail(value, owner, name, "a finite number > 0");
  }
  return value;
}

inline double requireNonNegative(double value, std::string_view owner, std::string_view name) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    require_detail::fail(value, owner, name, "a finite number >= 0");
  }
  return value;
}

// Finite and >= lo (a count of at least one, a period of at least the least one allowed).
inline double requireAtLeast(double value, double lo, std::string_view owner,
                             std::string_view name) {
  if (!(std::isfinite(value) && value >= lo)) {
    require_detail::fail(value, owner, name, "a finite number >= " + formatValues(&lo, 1));
  }
  return value;
}

// Finite and > lo, another value of the owner's: `lo_words` says which ("min_range").
inline double requireAbove(double value, double lo, std::string_view owner, std::string_view name,
                           std::string_view lo_words) {
  if (!(std::isfinite(value) && value > lo)) {
    require_detail::fail(
        value, owner, name,
        "a finite number > " + std::string(lo_words) + " (" + formatValues(&lo, 1) + ")");
  }
  return value;
}

// A filter's cut-off: > 0, +infinity being no filter at all (the plain difference).
inline double requireCutoff_hz(double value_hz, std::string_view owner, std::string_view name) {
  if (!(value_hz > 0.0)) require_detail::fail(value_hz, owner, name, "a number > 0 Hz");
  return value_hz;
}

inline double requireInRange(double value, double lo, double hi, std::string_view owner,
                             std::string_view name, Ends ends = Ends::kClosed) {
  const bool open_low = ends == Ends::kOpenLow || ends == Ends::kOpen;
  const bool open_high = ends == Ends::kOpenHigh || ends == Ends::kOpen;
  const bool inside = std::isfinite(value) && (open_low ? value > lo : value >= lo) &&
                      (open_high ? value < hi : value <= hi);
  if (!inside) {
    require_detail::fail(value, owner, name,
                         std::string("a number in ") + (open_low ? "(" : "[") +
                             formatValues(&lo, 1) + ", " + formatValues(&hi, 1) +
                             (open_high ? ")" : "]"));
  }
  return value;
}

// Every element of an Eigen matrix or vector finite (pass an Isometry's matrix()).
template <class Matrix>
const Matrix& requireFinite(const Matrix& m, std::string_view owner, std::string_view name) {
  if (!m.allFinite()) {
    throw InvalidValue(owner, name, formatValues(m.data(), static_cast<std::size_t>(m.size())),
                       "finite numbers");
  }
  return m;
}

}  // namespace uavsim
