#include "sim/flight_log.h"

#include "sim/physics/euler_angles.h"

namespace uavsim::sim {

bool FlightLog::sample(const FlightData& d, const Eigen::Vector4d& thrust_N,
                       const Eigen::Vector4d& rotor_speed_radps, std::vector<LogRow>& rows) {
  if (!clock_.due(d.n)) return false;
  LogRow row;
  row.t_s = d.t_s;
  row.p_W = d.x.p_W;
  row.v_W = d.x.v_W;
  row.rpy_rad = rollPitchYaw(d.x.q_WB);
  row.p_ref_W = d.ref.p_W;
  row.yaw_ref_rad = d.ref.yaw_rad;
  row.thrust_N = thrust_N;
  row.wind_W = d.wind_W;
  row.clearance_m = d.clearance_m;
  row.q_WB = Eigen::Vector4d(d.x.q_WB.w(), d.x.q_WB.x(), d.x.q_WB.y(), d.x.q_WB.z());
  row.omega_B = d.x.omega_B;
  row.rotor_speed_radps = rotor_speed_radps;
  rows.push_back(row);
  return true;
}

}  // namespace uavsim::sim
