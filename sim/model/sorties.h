#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace uavsim::sim {

// One span of an inspect_line stretch, in flight order: the phases (power_lines entries) hung
// between two supports, and the pass beside them.
struct StretchSpan {
  // The tower objects at its ends in flight order; empty where no tower stands (a support is then
  // the lines' shared end point).
  std::string from_tower, to_tower;
  std::vector<std::string> lines;
  // The pass in flight order: about every metre along the span, `standoff` horizontally beyond
  // the outermost conductor on the inspected side (of phases equally far out, the highest) and
  // `height_offset` above it, so it follows the
  // sag. At a tower where the line turns, a pass on the inside of the turn is cut where it meets
  // the next span's; on the outside the two are joined straight.
  std::vector<Eigen::Vector3d> pass_W;
  // Of pass_W, and of the straight piece joining it to the previous span's pass.
  double length_m = 0.0;
};

// What a sortie is estimated to cost: the vehicle in level flight at the reference's speed
// (sim/physics/endurance.h) and what the pack delivers at that power (docs/osm.md, "Sorties").
struct SortieModel {
  double speed_mps = 0.0;                           // trajectory.max_speed
  double power_W = 0.0;                             // electrical, at that speed
  std::optional<double> endurance_s, endurance_Wh;  // to the cut-off; none without a battery
  double reserve_pct = 20.0;                        // mission.reserve_pct
  // Of the endurance's energy a sortie may use: (1 - reserve_pct / 100) endurance_Wh.
  std::optional<double> usable_Wh;
  // The longest a sortie's estimate may last (the flight's time limit, with a margin); none: any.
  std::optional<double> max_time_s;
};

// One sortie: from a take-off point, out to the first of its spans, along them, and back.
struct Sortie {
  int takeoff = 0;  // index into the mission's take-off points
  Eigen::Vector3d takeoff_W = Eigen::Vector3d::Zero();
  int first_span = 0, last_span = 0;  // into the stretch, inclusive
  // Where it joins the first span's pass and leaves the last's (indices into their pass_W,
  // inclusive): the whole spans, 0 and the last point, unless the sortie flies a piece of a span
  // too long for one sortie.
  int first_point = 0, last_point = 0;
  double transit_m = 0.0;  // out and back, straight
  double pass_m = 0.0;     // along its spans
  double time_s = 0.0;
  double energy_Wh = 0.0;
  std::optional<double> reserve_pct;      // of the endurance's energy left at the end
  std::optional<double> charge_left_pct;  // the pack's state of charge at the end (planSorties)
  // Its estimate outlasts the model's max_time_s: a span (with the way out and back) too long for
  // the time allowed, flown alone rather than refused (planSorties).
  bool over_time_limit = false;
  double length_m() const { return transit_m + pass_m; }
};

// How far along its first span's pass a sortie joins it and along its last span's pass it
// leaves it (0 and that pass's length for whole spans), m.
struct SortieEnds {
  double from_m = 0.0, to_m = 0.0;
  bool from_tower = true,
       to_tower = true;  // it joins at the first span's start, leaves at the last's end
  bool whole_spans() const { return from_tower && to_tower; }
};
// The sorties an inspect_line stretch is flown in (planSorties(), sim/scenario/sortie_plan.h).
struct SortiePlan {
  SortieModel model;
  std::vector<Sortie> sorties;
  std::optional<int> unreachable;
  std::optional<Sortie> unreachable_best;  // that span alone from its best take-off point
};

}  // namespace uavsim::sim
