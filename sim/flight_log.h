#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/flight_data.h"
#include "sim/flight_result.h"
#include "sim/rate_clock.h"

namespace uavsim::sim {

// Stage "log": one trajectory.csv row at log_hz. Reads d (time, true state, the reference
// of the last control step, wind, the last clearance) and the rotors' thrusts and speeds.
class FlightLog {
 public:
  FlightLog(int physics_hz, int log_hz) : clock_(physics_hz, log_hz) {}

  // Appends a row to `rows` when step d.n is due one; returns whether it did.
  bool sample(const FlightData& d, const Eigen::Vector4d& thrust_N,
              const Eigen::Vector4d& rotor_speed_radps, std::vector<LogRow>& rows);

 private:
  RateClock clock_;
};

}  // namespace uavsim::sim
