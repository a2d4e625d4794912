#pragma once

#include <string>
#include <vector>

namespace uavsim::sim::geo {

// The geometry an import gives a power line's towers and conductors, from its voltage class and
// its `cables` and `wires` tags (docs/osm.md "Towers and conductors"). Every number here is
// chosen, not measured: typical of European lattice lines of each class, not of any one line.
struct VoltageClass {
  const char* name;               // "220 kV", for messages and mesh names
  double max_voltage_V;           // the class holds lines up to this voltage
  double phase_spacing_m;         // between neighbouring phases, across and up
  double lowest_attachment_m;     // the lowest conductor's attachment above the tower's base
  double insulator_m;             // the insulator string: attachment below its cross-arm
  double catenary_parameter_m;    // horizontal tension over weight per metre, c
  double min_ground_clearance_m;  // the sag is limited so the conductor keeps this above ground
  double conductor_radius_m;      // of one (sub)conductor
  double body_base_half_width_m;  // the tower's lattice body, square, tapering to ...
  double body_top_half_width_m;   // ... this at its top
};

// The class of a line of `voltage_V` (the tag's largest value); 0 (untagged) takes the class
// `untagged_V` instead.
const VoltageClass& voltageClass(double voltage_V);
const std::vector<VoltageClass>& voltageClasses();

// One phase's place on a tower: `lateral_m` across the line (positive to the left of the way's
// direction), `height_m` above the tower's base, of its attachment point.
struct PhaseSlot {
  double lateral_m = 0.0;
  double height_m = 0.0;
};

// The tower of a line: its phases' attachment points, its cross-arms and its height.
struct TowerDesign {
  const VoltageClass* vclass = nullptr;
  std::vector<PhaseSlot> phases;      // one per cable
  double height_m = 0.0;              // to the top of the peak
  std::vector<double> arm_heights_m;  // the cross-arms' centres above the base
  std::vector<double> arm_reach_m;    // each arm's half-length from the tower's axis
};

// `cables` split over the two sides (the left one takes the odd one), each side's cables over
// up to three levels from the top down, the extra ones of a level further out. A tagged
// `height_m` (> 0) moves the levels so that the peak is at that height; it must leave room for
// the levels (the caller checks it against minTowerHeight_m).
TowerDesign towerDesign(const VoltageClass& vclass, int cables, double height_m);
double minTowerHeight_m(const VoltageClass& vclass, int cables);

// Subconductors per phase for a `wires` value (single 1, double 2, triple 3, quad 4, ...);
// 0 when the value is not one of them.
int bundleCount(const std::string& wires);
constexpr double kBundleSpacing_m = 0.4;  // chosen: the common spacing of a twin bundle

// Parses an OSM length tag: "12", "12.5", "12 m", "12m"; returns false for anything else.
bool parseMetres(const std::string& text, double& out_m);

}  // namespace uavsim::sim::geo
