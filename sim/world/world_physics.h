#pragma once

#include "sim/model/world.h"
#include "sim/physics/ground_effect.h"
#include "sim/physics/physics_world.h"

namespace uavsim::sim {

// Adds every object, power line and landing pad of `world` to `physics` as a named
// static collision object: primitives as Bullet primitives, meshes and voxel surfaces
// as triangle-mesh BVH shapes, each line's conductors as one capsule chain. Obstacles
// are non-solid (a run ends at its first contact with one, and the penetration then
// reported is the real overlap); pads are solid, like the ground, so a vehicle can
// stand on them.
void addWorldToPhysics(const World& world, PhysicsWorld& physics);

// The ground effect of `world`'s surfaces under the rotors: its ground plane and the tops of
// its landing pads.
GroundEffect groundEffectOf(const VehicleParams& vehicle, const World& world);

}  // namespace uavsim::sim
