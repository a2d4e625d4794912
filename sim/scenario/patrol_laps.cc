#include "sim/scenario/patrol_laps.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace uavsim::sim {

std::optional<int> patrolLapsBeginningWithin(const Mission& m, const TrajectoryParams& trajectory,
                                             double max_time_s, int most) {
  const std::vector<Waypoint>& w = m.waypoints;
  double lap_s = 0.0;  // a lap's least time: from the last waypoint round to it again
  for (std::size_t i = 0; i < w.size(); ++i) {
    const Waypoint& from = w[(i + w.size() - 1) % w.size()];
    const double chord_m = (w[i].p_W - from.p_W).norm();
    lap_s +=
        std::max(0.0, chord_m - from.tolerance_m - w[i].tolerance_m) / trajectory.max_speed_mps +
        w[i].dwell_s;
  }
  if (!(lap_s > 0.0)) return std::nullopt;
  const double stop_s = trajectory.max_speed_mps / trajectory.max_accel_mps2 +
                        trajectory.max_accel_mps2 / trajectory.max_jerk_mps3;
  // Lap k >= 2 begins no sooner than (k - 2) laps after the first ends.
  const double laps = 3.0 + std::floor((max_time_s + stop_s) / lap_s);
  return laps >= most ? most : static_cast<int>(laps);
}

int patrolLapsToPlan(const Mission& m, const TrajectoryParams& trajectory, double max_time_s) {
  return patrolLapsBeginningWithin(m, trajectory, max_time_s, m.repeat).value_or(m.repeat);
}

}  // namespace uavsim::sim
