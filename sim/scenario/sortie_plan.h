#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/physics/vehicle_params.h"
#include "sim/scenario/line_stretch.h"

namespace uavsim::sim {

// What a sortie is estimated to cost: the vehicle in level flight at the reference's speed
// (sim/physics/endurance.h) and what the pack delivers at that power (docs/osm.md, "Sorties").
struct SortieModel {
  double speed_mps = 0.0;                           // trajectory.max_speed
  double power_W = 0.0;                             // electrical, at that speed
  std::optional<double> endurance_s, endurance_Wh;  // to the cut-off; none without a battery
  double reserve_pct = 20.0;                        // mission.reserve_pct
  // Of the endurance's energy a sortie may use: (1 - reserve_pct / 100) endurance_Wh.
  std::optional<double> usable_Wh;
};

// One sortie: from a take-off point, out to the first of its spans, along them, and back.
struct Sortie {
  int takeoff = 0;  // index into the mission's take-off points
  Eigen::Vector3d takeoff_W = Eigen::Vector3d::Zero();
  int first_span = 0, last_span = 0;  // into the stretch, inclusive
  double transit_m = 0.0;             // out and back, straight
  double pass_m = 0.0;                // along its spans
  double time_s = 0.0;
  double energy_Wh = 0.0;
  std::optional<double> reserve_pct;      // of the endurance's energy left at the end
  std::optional<double> charge_left_pct;  // the pack's state of charge at the end (planSorties)
  double length_m() const { return transit_m + pass_m; }
};

// The sortie model of `vehicle` flying at `speed_mps`.
SortieModel sortieModel(const VehicleParams& vehicle, double speed_mps, double reserve_pct);

// A sortie's estimate from take-off point `takeoff` over spans first..last: the length (straight
// out to the pass, along it, straight back) at the model's speed, plus max_speed / max_accel for
// each of three stops (take-off and landing, onto the pass, off it), a half turn of yaw at the
// reference's 1 rad/s and settle_s at the end; energy the model's power over that time plus the
// work of every climb (m g dz through the motor and ESC efficiencies).
Sortie estimateSortie(const std::vector<StretchSpan>& stretch, int first, int last, int takeoff,
                      const Eigen::Vector3d& takeoff_W, const VehicleParams& vehicle,
                      const SortieModel& model, double max_accel_mps2, double settle_s);

// What flying `time_s` at the model's power and climbing climb_m in all costs, and what it leaves
// of the endurance's energy and (with `charge_left`: the pack drawn in steps) of the pack's
// charge; none without a battery.
struct SortieEnergy {
  double energy_Wh = 0.0;
  std::optional<double> reserve_pct, charge_left_pct;
};
SortieEnergy sortieEnergy(const VehicleParams& vehicle, const SortieModel& model, double time_s,
                          double climb_m, bool charge_left = true);

// The stretch split into sorties, in order, each from the take-off point that costs it least
// (the nearest), each as long as it can be within the usable energy; all of it in one sortie
// without a battery. A span no take-off point reaches within the usable energy is `unreachable`
// (the first such, as an index), and the split stops there.
struct SortiePlan {
  SortieModel model;
  std::vector<Sortie> sorties;
  std::optional<int> unreachable;
  std::optional<Sortie> unreachable_best;  // that span alone from its best take-off point
};
SortiePlan planSorties(const std::vector<StretchSpan>& stretch,
                       const std::vector<Eigen::Vector3d>& takeoff_points_W,
                       const VehicleParams& vehicle, double max_speed_mps, double max_accel_mps2,
                       double settle_s, double reserve_pct);

}  // namespace uavsim::sim
