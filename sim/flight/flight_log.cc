#include "sim/flight/flight_log.h"

#include "sim/physics/euler_angles.h"

namespace uavsim::sim {

bool FlightLog::sample(const FlightModel& /*model*/, const FlightData& d,
                       std::vector<LogRow>& rows) {
  if (!clock_.due(d.n)) return false;
  LogRow row;
  row.t_s = d.t_s;
  row.p_W = d.x.p_W;
  row.v_W = d.x.v_W;
  row.rpy_rad = rollPitchYaw(d.x.q_WB);
  row.p_ref_W = d.ref.p_W;
  row.yaw_ref_rad = d.ref.yaw_rad;
  row.thrust_N = d.rotor_thrust_N;
  row.wind_W = d.wind_W;
  row.clearance_m = d.clearance_m;
  row.q_WB = {d.x.q_WB.w(), d.x.q_WB.x(), d.x.q_WB.y(), d.x.q_WB.z()};
  row.omega_B = d.x.omega_B;
  row.rotor_speed_radps = d.rotor_speed_radps;
  row.p_est_W = d.estimate.p_W;
  row.battery_v = d.battery_V;
  row.battery_remaining_pct = d.battery_remaining_pct;
  rows.push_back(row);
  return true;
}

}  // namespace uavsim::sim
