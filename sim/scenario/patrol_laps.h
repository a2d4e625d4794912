#pragma once

#include <optional>

#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The laps of a patrol with a fixed `repeat` that can begin before sim.max_time, at most
// mission.repeat: a lap after the first lasts at least its legs' chords, less the tolerances
// at both ends, at trajectory.max_speed, plus its dwells; one more lap, and a top-speed stop's
// time (max_speed / max_accel + max_accel / max_jerk), keep whatever the end of the reference
// changes (the smoother slows down to it) after sim.max_time. Laps past these are never flown,
// so neither planned nor joined: a patrol of 10,000 laps in a 30 s flight plans two or three.
// mission.repeat when a lap can last no time (every waypoint within the tolerances of the
// next).
int patrolLapsToPlan(const Mission& mission, const TrajectoryParams& trajectory, double max_time_s);

// The same count for any number of laps (a patrol `until_reserve`), at most `most`; none when a
// lap can last no time.
std::optional<int> patrolLapsBeginningWithin(const Mission& mission,
                                             const TrajectoryParams& trajectory, double max_time_s,
                                             int most);

}  // namespace uavsim::sim
