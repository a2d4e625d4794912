#pragma once

#include "sim/physics/ray_caster.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Tags of the range caster's shapes that are not world objects (a world object's tag is its
// index in World::objects).
constexpr int kRangeTagGround = -2;
constexpr int kRangeTagLine = -3;
constexpr int kRangeTagPad = -4;
constexpr int kRangeTagMoving = -5;

// The geometry a range sensor sees in `world`: every object (known or not: the sensor sees the
// real world), the ground, the pads, and each power line's conductors as wires seen with the
// beam divergence of `sensor`. Meshes and voxel surfaces become Bullet triangle BVHs.
void addWorldToCaster(const World& world, const RangeSensorParams& sensor, RayCaster& caster);

}  // namespace uavsim::sim
