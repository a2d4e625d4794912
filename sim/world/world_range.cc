#include "sim/world/world_range.h"

#include <type_traits>
#include <variant>

#include "sim/scenario/per_mesh_cache.h"
#include "sim/world/shared_bullet_mesh.h"

namespace uavsim::sim {
namespace {

// The ground: a slab like the physics' ground, wide enough for any ray, its top face the ground.
constexpr double kGroundWidth_m = 200e3;
constexpr double kGroundThickness_m = 100.0;

Eigen::Isometry3d groundPose(double height_m) {
  return Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, height_m - 0.5 * kGroundThickness_m));
}

Eigen::Isometry3d padPose(const LandingPad& pad) {
  return Eigen::Isometry3d(
      Eigen::Translation3d(pad.position_W - Eigen::Vector3d(0, 0, 0.5 * LandingPad::kThickness_m)));
}

// One EmbreeMesh per distinct mesh alive in the process (every flight of a batch shares it).
std::shared_ptr<const EmbreeMesh> sharedEmbreeMesh(const std::shared_ptr<const TriangleMesh>& mesh,
                                                   const std::string& owner) {
  if (!mesh) throw std::invalid_argument(owner + ": the mesh was not loaded");
  static PerMeshCache<EmbreeMesh> cache;
  return cache.get(mesh, [&](const TriangleMesh& m) {
    return std::make_shared<const EmbreeMesh>(m.vertices_m, m.triangles, owner);
  });
}

// Objects [first, end) of `world` into `caster` (a RangeSceneBuilder or the BulletRayCaster),
// meshes as meshOf(mesh, owner) gives them.
template <typename Caster, typename MeshOf>
void addObjects(const World& world, std::size_t first, Caster& caster, const MeshOf& meshOf) {
  for (std::size_t i = first; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    const int tag = static_cast<int>(i);
    const std::string owner = "object '" + o.name + "'";
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, BoxShape>) {
            caster.addBox(shape.size_m, o.X_WO, tag);
          } else if constexpr (std::is_same_v<T, SphereShape>) {
            caster.addSphere(shape.radius_m, o.X_WO, tag);
          } else if constexpr (std::is_same_v<T, CylinderShape>) {
            caster.addCylinder(shape.radius_m, shape.height_m, o.X_WO, tag);
          } else if constexpr (std::is_same_v<T, MeshShape>) {
            caster.addTriangleMesh(meshOf(shape.mesh, owner), o.X_WO, tag);
          } else {
            caster.addTriangleMesh(meshOf(shape.surface, owner), o.X_WO, tag);
          }
        },
        o.shape);
  }
}

// The power lines' conductors, the pads and the ground.
template <typename Caster>
void addFixtures(const World& world, Caster& caster) {
  for (const PowerLine& line : world.power_lines) {
    for (const Capsule& c : line.capsules) caster.addWire(c.a_W, c.b_W, c.radius_m, kRangeTagLine);
  }
  for (const LandingPad& pad : world.landing_pads) {
    caster.addBox({pad.size_m.x(), pad.size_m.y(), LandingPad::kThickness_m}, padPose(pad),
                  kRangeTagPad);
  }
  if (world.ground_height_m) {
    caster.addBox({kGroundWidth_m, kGroundWidth_m, kGroundThickness_m},
                  groundPose(*world.ground_height_m), kRangeTagGround);
  }
}

}  // namespace

WireModel wireModelOf(const RangeSensorParams& sensor) {
  return {sensor.beam_divergence_rad, sensor.min_return_fraction};
}

WorldRangeScene worldRangeScene(const World& world, const WireModel& wires) {
  RangeSceneBuilder b(wires);
  addObjects(world, 0, b, sharedEmbreeMesh);
  addFixtures(world, b);
  return {b.build(), world.objects.size()};
}

RayCaster worldCaster(const World& world, const RangeSensorParams& sensor,
                      const WorldRangeScene* shared) {
  const WireModel wires = wireModelOf(sensor);
  if (shared == nullptr || !shared->scene || !(shared->scene->wireModel() == wires) ||
      shared->objects > world.objects.size()) {
    return RayCaster({worldRangeScene(world, wires).scene});
  }
  if (shared->objects == world.objects.size()) return RayCaster({shared->scene});
  RangeSceneBuilder extra(wires);
  addObjects(world, shared->objects, extra, sharedEmbreeMesh);
  return RayCaster({shared->scene, extra.build()});
}

void addWorldToBulletCaster(const World& world, const RangeSensorParams& sensor,
                            BulletRayCaster& caster) {
  caster.setWireModel(sensor.beam_divergence_rad, sensor.min_return_fraction);
  addObjects(world, 0, caster, sharedBulletMesh);
  addFixtures(world, caster);
}

}  // namespace uavsim::sim
