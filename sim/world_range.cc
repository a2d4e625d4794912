#include "sim/world_range.h"

#include <type_traits>
#include <variant>

#include "sim/shared_bullet_mesh.h"

namespace uavsim::sim {

void addWorldToCaster(const World& world, const RangeSensorParams& sensor, RayCaster& caster) {
  caster.setWireModel(sensor.beam_divergence_rad, sensor.min_return_fraction);
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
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
            caster.addTriangleMesh(sharedBulletMesh(shape.mesh, owner), o.X_WO, tag);
          } else {
            caster.addTriangleMesh(sharedBulletMesh(shape.surface, owner), o.X_WO, tag);
          }
        },
        o.shape);
  }
  for (const PowerLine& line : world.power_lines) {
    for (const Capsule& c : line.capsules) caster.addWire(c.a_W, c.b_W, c.radius_m, kRangeTagLine);
  }
  for (const LandingPad& pad : world.landing_pads) {
    const Eigen::Isometry3d X_WO(Eigen::Translation3d(
        pad.position_W - Eigen::Vector3d(0, 0, 0.5 * LandingPad::kThickness_m)));
    caster.addBox({pad.size_m.x(), pad.size_m.y(), LandingPad::kThickness_m}, X_WO, kRangeTagPad);
  }
  if (world.ground_height_m) {
    // A slab like the physics' ground: wide enough for any ray, its top face the ground.
    constexpr double kWidth_m = 200e3;
    constexpr double kThickness_m = 100.0;
    const Eigen::Isometry3d X_WO(
        Eigen::Translation3d(0.0, 0.0, *world.ground_height_m - 0.5 * kThickness_m));
    caster.addBox({kWidth_m, kWidth_m, kThickness_m}, X_WO, kRangeTagGround);
  }
}

}  // namespace uavsim::sim
