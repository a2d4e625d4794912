#include "sim/scenario/sortie_plan.h"

#include <algorithm>

#include "control/gravity.h"
#include "planning/bspline_trajectory.h"
#include "sim/physics/endurance.h"

namespace uavsim::sim {
namespace {

// The turn in place a reference may begin with, at its yaw limit.
constexpr double kYawTurn_rad = 3.141592653589793;

}  // namespace

SortieModel sortieModel(const VehicleParams& vehicle, double speed_mps, double reserve_pct) {
  SortieModel m;
  m.speed_mps = speed_mps;
  m.power_W = levelFlight(vehicle, speed_mps).electrical_power_W;
  m.reserve_pct = reserve_pct;
  if (vehicle.battery) {
    const Endurance e = enduranceAt(*vehicle.battery, m.power_W);
    m.endurance_s = e.time_s;
    m.endurance_Wh = e.energy_Wh;
    m.usable_Wh = (1.0 - reserve_pct / 100.0) * e.energy_Wh;
  }
  return m;
}

Sortie estimateSortie(const std::vector<StretchSpan>& stretch, int first, int last, int takeoff,
                      const Eigen::Vector3d& takeoff_W, const VehicleParams& vehicle,
                      const SortieModel& model, double max_accel_mps2, double settle_s) {
  Sortie s;
  s.takeoff = takeoff;
  s.takeoff_W = takeoff_W;
  s.first_span = first;
  s.last_span = last;
  double climb_m = 0.0;
  const auto leg = [&](const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W) {
    climb_m += std::max(0.0, b_W.z() - a_W.z());
    return (b_W - a_W).norm();
  };
  const std::vector<Eigen::Vector3d>& entry = stretch[static_cast<std::size_t>(first)].pass_W;
  const std::vector<Eigen::Vector3d>& exit = stretch[static_cast<std::size_t>(last)].pass_W;
  s.transit_m = leg(takeoff_W, entry.front()) + leg(exit.back(), takeoff_W);
  for (int k = first; k <= last; ++k) {
    const std::vector<Eigen::Vector3d>& pass = stretch[static_cast<std::size_t>(k)].pass_W;
    if (k > first)
      s.pass_m += leg(stretch[static_cast<std::size_t>(k - 1)].pass_W.back(), pass.front());
    for (std::size_t i = 1; i < pass.size(); ++i) s.pass_m += leg(pass[i - 1], pass[i]);
  }
  // Stops: at take-off and landing, and where the path turns onto the pass and off it (the
  // sharp turns of a sortie stop the vehicle: sim/mission_planner.cc), each v / a more than at
  // cruise; and at most a half turn of yaw in place before it sets off.
  constexpr int kStops = 3;
  s.time_s = s.length_m() / model.speed_mps + kStops * model.speed_mps / max_accel_mps2 +
             kYawTurn_rad / planning::BsplineTrajectoryOptions().max_yaw_rate_radps + settle_s;
  const SortieEnergy e = sortieEnergy(vehicle, model, s.time_s, climb_m, false);
  s.energy_Wh = e.energy_Wh;
  s.reserve_pct = e.reserve_pct;
  return s;
}

SortieEnergy sortieEnergy(const VehicleParams& vehicle, const SortieModel& model, double time_s,
                          double climb_m, bool charge_left) {
  SortieEnergy e;
  const double efficiency =
      vehicle.battery ? vehicle.battery->motor_efficiency * vehicle.battery->esc_efficiency : 1.0;
  e.energy_Wh = (model.power_W * time_s +
                 vehicle.mass_kg * control::kStandardGravity_mps2 * climb_m / efficiency) /
                3600.0;
  if (model.endurance_Wh) {
    e.reserve_pct = 100.0 * (1.0 - e.energy_Wh / *model.endurance_Wh);
  }
  if (model.endurance_Wh && charge_left) {
    // The pack drawn at the model's power for as long as the sortie's energy lasts at it.
    e.charge_left_pct = 100.0 * chargeLeftAfter(*vehicle.battery, model.power_W,
                                                3600.0 * e.energy_Wh / model.power_W);
  }
  return e;
}

SortiePlan planSorties(const std::vector<StretchSpan>& stretch,
                       const std::vector<Eigen::Vector3d>& takeoff_points_W,
                       const VehicleParams& vehicle, double max_speed_mps, double max_accel_mps2,
                       double settle_s, double reserve_pct) {
  SortiePlan plan;
  plan.model = sortieModel(vehicle, max_speed_mps, reserve_pct);
  const int n = static_cast<int>(stretch.size());
  // The cheapest sortie over first..last, and whether it fits.
  const auto best = [&](int first, int last) {
    std::optional<Sortie> out;
    for (std::size_t t = 0; t < takeoff_points_W.size(); ++t) {
      Sortie s = estimateSortie(stretch, first, last, static_cast<int>(t), takeoff_points_W[t],
                                vehicle, plan.model, max_accel_mps2, settle_s);
      if (!out || s.energy_Wh < out->energy_Wh) out = s;
    }
    return *out;
  };
  const auto fits = [&](const Sortie& s) {
    return !plan.model.usable_Wh || s.energy_Wh <= *plan.model.usable_Wh;
  };
  // Greedy: each sortie as long as it fits. A sub-stretch of a sortie that fits fits too (from
  // the same take-off point the legs out and back are no longer than the way round by the
  // spans left out), so this gives the fewest sorties.
  for (int first = 0; first < n;) {
    Sortie chosen = best(first, first);
    if (!fits(chosen)) {
      plan.unreachable = first;
      plan.unreachable_best = chosen;
      return plan;
    }
    int last = first;
    while (last + 1 < n) {
      const Sortie longer = best(first, last + 1);
      if (!fits(longer)) break;
      chosen = longer;
      ++last;
    }
    if (plan.model.endurance_Wh) {
      chosen.charge_left_pct =
          100.0 * chargeLeftAfter(*vehicle.battery, plan.model.power_W,
                                  3600.0 * chosen.energy_Wh / plan.model.power_W);
    }
    plan.sorties.push_back(chosen);
    first = last + 1;
  }
  return plan;
}

}  // namespace uavsim::sim
