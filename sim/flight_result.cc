#include "sim/flight_result.h"

namespace uavsim::sim {

const char* failureName(Failure failure) {
  switch (failure) {
    case Failure::kNone:
      return "none";
    case Failure::kCollision:
      return "collision";
    case Failure::kTimeout:
      return "timeout";
    case Failure::kDiverged:
      return "diverged";
    case Failure::kClearance:
      return "clearance";
    case Failure::kNoPath:
      return "no_path";
    case Failure::kLanding:
      return "landing";
    case Failure::kBattery:
      return "battery";
    case Failure::kOutOfBounds:
      return "out_of_bounds";
    case Failure::kBlocked:
      return "blocked";
  }
  return "unknown";
}

const ObjectClearance* FlightResult::minClearance() const {
  const ObjectClearance* best = nullptr;
  for (const ObjectClearance& c : clearance_per_object) {
    if (!best || c.min_m < best->min_m) best = &c;
  }
  return best;
}

}  // namespace uavsim::sim
