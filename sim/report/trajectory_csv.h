#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "sim/flight/flight_result.h"

namespace uavsim::sim {

// trajectory.csv's columns, in order: the contract's (SCENARIO_FORMAT.md) first and as it
// lists them, then the extensions appended after them: the attitude quaternion (w, x, y, z),
// the body rates (rad/s, body frame), the rotor speeds (rad/s), the position the controller
// was given (the estimate; the truth with controller.estimator truth), the battery's voltage
// under load (V) and state of charge (%). One list for every writer of the file.
inline constexpr std::string_view kTrajectoryCsvColumns[] = {
    "t",        "x",        "y",      "z",      "vx",        "vy",         "vz",       "roll",
    "pitch",    "yaw",      "x_ref",  "y_ref",  "z_ref",     "yaw_ref",    "thrust_1", "thrust_2",
    "thrust_3", "thrust_4", "wind_x", "wind_y", "wind_z",    "clearance",  "qw",       "qx",
    "qy",       "qz",       "wx",     "wy",     "wz",        "rotor_1",    "rotor_2",  "rotor_3",
    "rotor_4",  "x_est",    "y_est",  "z_est",  "battery_v", "battery_pct"};
inline constexpr std::size_t kTrajectoryCsvContractColumns = 22;  // "t" to "clearance"

// One row's values in kTrajectoryCsvColumns' order; none where a value is absent (clearance
// with nothing to be near, the battery's without one), which the file leaves empty.
std::array<std::optional<double>, std::size(kTrajectoryCsvColumns)> trajectoryCsvValues(
    const LogRow& row);

// trajectory.csv of one run: the header and one row per logged step. Numbers are
// printed with enough digits to round-trip; an absent value is an empty field.
std::string trajectoryCsv(const FlightResult& result);

}  // namespace uavsim::sim
