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

bool World::hasUnknownObjects() const {
  for (const WorldObject& o : objects) {
    if (!o.known) return true;
  }
  return false;
}

World knownPart(const World& world) {
  World known = world;
  std::erase_if(known.objects, [](const WorldObject& o) { return !o.known; });
  return known;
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
