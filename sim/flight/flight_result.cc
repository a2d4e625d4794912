#include "sim/flight/flight_result.h"

#include "sim/scenario/sortie_plan.h"

namespace uavsim::sim {

std::optional<SortieSummary> sortieSummary(const Mission& m) {
  if (m.stretch.empty() || m.sorties.sorties.empty()) return std::nullopt;
  const Sortie& s = m.sorties.sorties[static_cast<std::size_t>(m.sortie - 1)];
  SortieSummary out;
  out.sortie = m.sortie;
  out.of = static_cast<int>(m.sorties.sorties.size());
  out.takeoff_W = s.takeoff_W;
  out.from_tower = m.stretch[static_cast<std::size_t>(s.first_span)].from_tower;
  out.to_tower = m.stretch[static_cast<std::size_t>(s.last_span)].to_tower;
  out.spans = s.last_span - s.first_span + 1;
  const SortieEnds ends = sortieEnds(m.stretch, s);
  if (!ends.whole_spans()) out.piece = ends;
  out.length_m = s.length_m();
  out.time_s = s.time_s;
  out.energy_wh = s.energy_Wh;
  out.reserve_pct = s.reserve_pct;
  out.charge_left_pct = s.charge_left_pct;
  out.over_time_limit = s.over_time_limit;
  return out;
}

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
