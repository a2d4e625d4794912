#include "sim/scenario/world.h"

namespace uavsim::sim {

const char* objectClassName(ObjectClass c) {
  switch (c) {
    case ObjectClass::kTower:
      return "tower";
    case ObjectClass::kTree:
      return "tree";
    case ObjectClass::kBuilding:
      return "building";
    case ObjectClass::kHill:
      return "hill";
    case ObjectClass::kLine:
      return "line";
    case ObjectClass::kPad:
      return "pad";
    case ObjectClass::kGeneric:
      return "generic";
  }
  return "generic";
}

const PowerLine* World::findLine(const std::string& line_name) const {
  for (const PowerLine& l : power_lines) {
    if (l.name == line_name) return &l;
  }
  return nullptr;
}

const LandingPad* World::findPad(const std::string& pad_name) const {
  for (const LandingPad& p : landing_pads) {
    if (p.name == pad_name) return &p;
  }
  return nullptr;
}

}  // namespace uavsim::sim
