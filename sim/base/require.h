#pragma once

// The simulator's validation family (control/ and planning/ keep their own: they stand alone).

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace uavsim::sim {

// A value a library refuses. what() is "OWNER: NAME is VALUE; expected EXPECTED"; `name` is the
// value as its owner spells it (a field of its parameters: "sigma_m", "attitude.kp[2]"), so that
// the scenario loader can relocate the error to the file, line and key that set it.
class InvalidValue : public std::invalid_argument {
 public:
  InvalidValue(std::string_view owner, std::string_view name, std::string value,
               std::string expected);
  const std::string& owner() const noexcept { return owner_; }
  const std::string& name() const noexcept { return name_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& expected() const noexcept { return expected_; }

 private:
  std::string owner_, name_, value_, expected_;
};

// Which ends of an interval belong to it.
enum class Ends { kClosed, kOpenLow, kOpenHigh, kOpen };

// Each returns `value` when it is what the name says, and throws InvalidValue otherwise.
double requireFinite(double value, std::string_view owner, std::string_view name);
double requirePositive(double value, std::string_view owner, std::string_view name);  // > 0
double requireNonNegative(double value, std::string_view owner, std::string_view name);
double requireInRange(double value, double lo, double hi, std::string_view owner,
                      std::string_view name, Ends ends = Ends::kClosed);

// The text of `count` numbers, "[a, b, c]" (one: "a"), as the errors print them.
std::string formatValues(const double* values, std::size_t count);

// Every element of an Eigen matrix or vector finite (pass an Isometry's matrix()).
template <class Matrix>
const Matrix& requireFinite(const Matrix& m, std::string_view owner, std::string_view name) {
  if (!m.allFinite()) {
    throw InvalidValue(owner, name, formatValues(m.data(), static_cast<std::size_t>(m.size())),
                       "finite numbers");
  }
  return m;
}

}  // namespace uavsim::sim
