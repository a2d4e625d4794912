#include "sim/report/detail_csv.h"

#include <cstdio>

namespace uavsim::sim {

const char* const kDetailCsvHeader =
    "t,x,y,z,vx,vy,vz,qw,qx,qy,qz,wx,wy,wz,rotor_1,rotor_2,rotor_3,rotor_4,rotor_accel_1,"
    "rotor_accel_2,rotor_accel_3,rotor_accel_4,thrust_factor_1,thrust_factor_2,thrust_factor_3,"
    "thrust_factor_4,wind_x,wind_y,wind_z";

std::string detailCsv(const FlightResult& r) {
  std::string out = kDetailCsvHeader;
  out += '\n';
  out.reserve(out.size() + r.detail.size() * 29 * 24);
  char buffer[64];
  const auto put = [&](double v, char sep) {
    const int n = std::snprintf(buffer, sizeof buffer, "%.17g%c", v, sep);
    out.append(buffer, static_cast<std::size_t>(n));
  };
  for (const DetailRow& row : r.detail) {
    put(row.t_s, ',');
    for (int i = 0; i < 3; ++i) put(row.p_W[i], ',');
    for (int i = 0; i < 3; ++i) put(row.v_W[i], ',');
    for (int i = 0; i < 4; ++i) put(row.q_WB[i], ',');
    for (int i = 0; i < 3; ++i) put(row.omega_B[i], ',');
    for (int i = 0; i < 4; ++i) put(row.rotor_speed_radps[i], ',');
    for (int i = 0; i < 4; ++i) put(row.rotor_accel_radps2[i], ',');
    for (int i = 0; i < 4; ++i) put(row.thrust_factor[i], ',');
    for (int i = 0; i < 3; ++i) put(row.wind_W[i], i == 2 ? '\n' : ',');
  }
  return out;
}

}  // namespace uavsim::sim
