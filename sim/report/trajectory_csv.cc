#include "sim/report/trajectory_csv.h"

#include <charconv>

namespace uavsim::sim {

std::array<std::optional<double>, std::size(kTrajectoryCsvColumns)> trajectoryCsvValues(
    const LogRow& r) {
  return {r.t_s,
          r.p_W.x(),
          r.p_W.y(),
          r.p_W.z(),
          r.v_W.x(),
          r.v_W.y(),
          r.v_W.z(),
          r.rpy_rad.x(),
          r.rpy_rad.y(),
          r.rpy_rad.z(),
          r.p_ref_W.x(),
          r.p_ref_W.y(),
          r.p_ref_W.z(),
          r.yaw_ref_rad,
          r.thrust_N[0],
          r.thrust_N[1],
          r.thrust_N[2],
          r.thrust_N[3],
          r.wind_W.x(),
          r.wind_W.y(),
          r.wind_W.z(),
          r.clearance_m,
          r.q_WB[0],
          r.q_WB[1],
          r.q_WB[2],
          r.q_WB[3],
          r.omega_B.x(),
          r.omega_B.y(),
          r.omega_B.z(),
          r.rotor_speed_radps[0],
          r.rotor_speed_radps[1],
          r.rotor_speed_radps[2],
          r.rotor_speed_radps[3],
          r.p_est_W.x(),
          r.p_est_W.y(),
          r.p_est_W.z(),
          r.battery_v,
          r.battery_remaining_pct};
}

std::string trajectoryCsv(const FlightResult& r) {
  std::string out;
  for (const std::string_view c : kTrajectoryCsvColumns) {
    out += out.empty() ? "" : ",";
    out += c;
  }
  out += '\n';
  out.reserve(out.size() + r.log.size() * 460);
  char buffer[64];
  for (const LogRow& row : r.log) {
    const auto values = trajectoryCsvValues(row);
    for (std::size_t i = 0; i < values.size(); ++i) {
      const char sep = i + 1 == values.size() ? '\n' : ',';
      if (!values[i]) {
        out += sep;
        continue;
      }
      // printf's %.10g, by the standard's definition of to_chars, without printf's cost (most of
      // writing a run's outputs).
      char* end =
          std::to_chars(buffer, buffer + sizeof buffer, *values[i], std::chars_format::general, 10)
              .ptr;
      *end++ = sep;
      out.append(buffer, static_cast<std::size_t>(end - buffer));
    }
  }
  return out;
}

}  // namespace uavsim::sim
