#include "sim/report/trajectory_csv.h"

#include <cstdio>

namespace uavsim::sim {

const char* const kTrajectoryCsvHeader =
    "t,x,y,z,vx,vy,vz,roll,pitch,yaw,x_ref,y_ref,z_ref,yaw_ref,thrust_1,thrust_2,thrust_3,"
    "thrust_4,wind_x,wind_y,wind_z,clearance";

std::string trajectoryCsv(const FlightResult& r) {
  std::string out = kTrajectoryCsvHeader;
  out += '\n';
  out.reserve(out.size() + r.log.size() * 260);
  char buffer[64];
  const auto put = [&](double v, char sep) {
    const int n = std::snprintf(buffer, sizeof buffer, "%.10g%c", v, sep);
    out.append(buffer, static_cast<std::size_t>(n));
  };
  for (const LogRow& row : r.log) {
    put(row.t_s, ',');
    for (int i = 0; i < 3; ++i) put(row.p_W[i], ',');
    for (int i = 0; i < 3; ++i) put(row.v_W[i], ',');
    for (int i = 0; i < 3; ++i) put(row.rpy_rad[i], ',');
    for (int i = 0; i < 3; ++i) put(row.p_ref_W[i], ',');
    put(row.yaw_ref_rad, ',');
    for (int i = 0; i < 4; ++i) put(row.thrust_N[i], ',');
    for (int i = 0; i < 3; ++i) put(row.wind_W[i], ',');
    if (row.clearance_m) {
      put(*row.clearance_m, '\n');
    } else {
      out += '\n';
    }
  }
  return out;
}

}  // namespace uavsim::sim
