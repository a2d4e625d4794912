#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/sorties.h"
#include "sim/model/world.h"
#include "sim/scenario/key_location.h"

namespace uavsim::sim {

// What names the stretch: a circuit (the spans of one power line), and optionally the towers it
// runs between; and the keys they were written at, for errors.
struct StretchRequest {
  std::string circuit;  // empty: the circuit holding both towers
  std::string from_tower, to_tower;
  Eigen::Vector3d start_W = Eigen::Vector3d::Zero();  // the side the pass is flown on faces it
  double standoff_m = 5.0;
  double height_offset_m = 2.0;
  KeyLocation circuit_key, from_key, to_key;
};

// The spans of a circuit in order (docs/osm.md, "Inspecting a line"). A support is the tower
// object (class tower) whose box, horizontally and grown by 1 m, holds a line's end, the
// nearest one if several do; where none does, the lines' ends within 0.5 m of each other. The
// lines between the same two supports are one span. Without towers named, the circuit must be
// one chain, flown from its end nearer start_W; with both named, the spans between them, from
// from_tower. The pass is on the side of the first span that faces start_W, and stays on that
// side (left or right of the direction of flight) span after span. Throws LoadError at the keys
// for a circuit the world lacks, a tower not on it, a circuit that branches or is broken, and
// towers given without a circuit that several circuits or none pass.
std::vector<StretchSpan> lineStretch(const World& world, const StretchRequest& request);

}  // namespace uavsim::sim
