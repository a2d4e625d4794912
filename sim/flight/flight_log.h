#pragma once

#include <Eigen/Core>
#include <vector>

#include "sim/flight/flight_data.h"
#include "sim/flight/flight_model.h"
#include "sim/flight/flight_result.h"
#include "sim/flight/rate_clock.h"

namespace uavsim::sim {

// Stage "log": one trajectory.csv row at log_hz. Reads d (time, true state, the estimate, the
// reference of the last control step, wind, the last clearance, the rotors, the battery).
class FlightLog {
 public:
  FlightLog(int physics_hz, int log_hz) : clock_(physics_hz, log_hz) {}

  // Appends a row to `rows` when step d.n is due one; returns whether it did.
  bool sample(const FlightModel& model, const FlightData& d, std::vector<LogRow>& rows);

 private:
  RateClock clock_;
};

}  // namespace uavsim::sim
