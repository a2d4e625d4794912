#include "sim/world/world_physics.h"

#include <utility>
#include <vector>

#include "sim/world/shared_bullet_mesh.h"

namespace uavsim::sim {
namespace {

int addMesh(PhysicsWorld& physics, const WorldObject& o,
            const std::shared_ptr<const TriangleMesh>& mesh) {
  return physics.addStaticTriangleMesh(o.name, objectClassName(o.object_class),
                                       sharedBulletMesh(mesh, "object '" + o.name + "'"), o.X_WO);
}

}  // namespace

void addWorldToPhysics(const World& world, PhysicsWorld& physics) {
  for (const WorldObject& o : world.objects) {
    const std::string cls = objectClassName(o.object_class);
    const int id = std::visit(
        [&](const auto& shape) -> int {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, BoxShape>) {
            return physics.addStaticBox(o.name, cls, shape.size_m, o.X_WO);
          } else if constexpr (std::is_same_v<T, SphereShape>) {
            return physics.addStaticSphere(o.name, cls, shape.radius_m, o.X_WO.translation());
          } else if constexpr (std::is_same_v<T, CylinderShape>) {
            return physics.addStaticCylinder(o.name, cls, shape.radius_m, shape.height_m, o.X_WO);
          } else if constexpr (std::is_same_v<T, MeshShape>) {
            return addMesh(physics, o, shape.mesh);
          } else {
            return addMesh(physics, o, shape.surface);
          }
        },
        o.shape);
    physics.setSolid(id, false);
  }
  for (const PowerLine& line : world.power_lines) {
    std::vector<Eigen::Vector3d> a_W, b_W;
    for (const Capsule& c : line.capsules) {
      a_W.push_back(c.a_W);
      b_W.push_back(c.b_W);
    }
    physics.setSolid(physics.addStaticCapsuleChain(line.name, "line", line.radius_m, a_W, b_W),
                     false);
  }
  for (const LandingPad& pad : world.landing_pads) {
    const Eigen::Isometry3d X_WO(Eigen::Translation3d(
        pad.position_W - Eigen::Vector3d(0, 0, 0.5 * LandingPad::kThickness_m)));
    physics.addStaticBox(pad.name, "pad",
                         {pad.size_m.x(), pad.size_m.y(), LandingPad::kThickness_m}, X_WO);
  }
}

GroundEffect groundEffectOf(const VehicleParams& vehicle, const World& world) {
  std::vector<GroundEffect::Surface> pads;
  for (const LandingPad& pad : world.landing_pads) {
    const Eigen::Vector2d half = 0.5 * pad.size_m;
    pads.push_back(
        {pad.position_W.head<2>() - half, pad.position_W.head<2>() + half, pad.position_W.z()});
  }
  return GroundEffect(vehicle, world.ground_height_m, std::move(pads));
}

}  // namespace uavsim::sim
