#pragma once

#include <cstddef>
#include <memory>

#include "sim/model/world.h"
#include "sim/physics/bullet_ray_caster.h"
#include "sim/physics/range_scene.h"
#include "sim/physics/ray_caster.h"
#include "sim/sensors/range_sensor_options.h"

namespace uavsim::sim {

// Tags of the range caster's shapes that are not world objects (a world object's tag is its
// index in World::objects).
constexpr int kRangeTagGround = -2;
constexpr int kRangeTagLine = -3;
constexpr int kRangeTagPad = -4;
constexpr int kRangeTagMoving = -5;

// How `sensor`'s beams see thin conductors.
WireModel wireModelOf(const RangeSensorParams& sensor);

// The fixed geometry a range sensor sees in a world, built once to be shared (a batch's runs,
// every thread): its ground, pads, power lines (conductors seen with the wire model) and its first
// `objects` objects, known or not (the sensor sees the real world). Meshes and voxel surfaces are
// instances of one EmbreeMesh per distinct mesh in the process.
struct WorldRangeScene {
  std::shared_ptr<const RangeScene> scene;
  std::size_t objects = 0;
};
WorldRangeScene worldRangeScene(const World& world, const WireModel& wires);

// The caster of a flight in `world` with `sensor`: `shared` when it is given and sees with the
// sensor's wire model, plus a scene of the objects beyond those it holds (a batch run's random
// obstacles); otherwise a scene of the whole world of its own. `shared` must describe the first
// shared->objects objects of `world`, its lines, pads and ground exactly.
RayCaster worldCaster(const World& world, const RangeSensorParams& sensor,
                      const WorldRangeScene* shared = nullptr);

// The same world in the Bullet caster, the reference the Embree caster is checked against.
void addWorldToBulletCaster(const World& world, const RangeSensorParams& sensor,
                            BulletRayCaster& caster);

}  // namespace uavsim::sim
