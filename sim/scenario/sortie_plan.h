#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "sim/model/sorties.h"
#include "sim/physics/vehicle_params.h"
#include "sim/scenario/line_stretch.h"

namespace uavsim::sim {

// The sortie model of `vehicle` flying at `speed_mps`.
SortieModel sortieModel(const VehicleParams& vehicle, double speed_mps, double reserve_pct);

// A sortie's estimate from take-off point `takeoff` over spans first..last (from pass point
// first_point of the first to last_point of the last; -1: its last point): the length (straight
// out to the pass, along it, straight back) at the model's speed, plus max_speed / max_accel for
// each of three stops (take-off and landing, onto the pass, off it), a half turn of yaw at the
// reference's 1 rad/s and settle_s at the end; energy the model's power over that time plus the
// work of every climb (m g dz through the motor and ESC efficiencies).
Sortie estimateSortie(const std::vector<StretchSpan>& stretch, int first, int last, int takeoff,
                      const Eigen::Vector3d& takeoff_W, const VehicleParams& vehicle,
                      const SortieModel& model, double max_accel_mps2, double settle_s,
                      int first_point = 0, int last_point = -1);

// The pass a sortie flies: its spans' passes one after the other, from its first point to its
// last.
std::vector<Eigen::Vector3d> sortiePass(const std::vector<StretchSpan>& stretch,
                                        const Sortie& sortie);

// How far along its first span's pass a sortie joins it and along its last span's pass it
// leaves it (sim/model/sorties.h).
SortieEnds sortieEnds(const std::vector<StretchSpan>& stretch, const Sortie& sortie);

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
// (the nearest), each as many whole spans as fit within the usable energy and max_time_s; all of
// it in one sortie without a battery or a time limit. A span no sortie can fly whole on the
// battery is flown in pieces, each sortie as much of it as the energy allows, out from the
// take-off point that costs that piece least and back (so a long span is inspected from both
// ends). A span of which not even its first metre can be flown on the battery is `unreachable`
// (the first such, as an index), and the split stops there. The time limit only splits between
// spans: a span (or piece) whose sortie alone outlasts it is flown as a sortie of its own, marked
// over_time_limit, never refused (a short sim.max_time for a quick look still flies).
SortiePlan planSorties(const std::vector<StretchSpan>& stretch,
                       const std::vector<Eigen::Vector3d>& takeoff_points_W,
                       const VehicleParams& vehicle, double max_speed_mps, double max_accel_mps2,
                       double settle_s, double reserve_pct,
                       std::optional<double> max_time_s = std::nullopt);

}  // namespace uavsim::sim
