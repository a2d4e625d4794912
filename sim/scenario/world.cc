#include "sim/scenario/world.h"

#include <type_traits>

namespace uavsim::sim {

World knownPart(const World& world) {
  World known = world;
  std::erase_if(known.objects, [](const WorldObject& o) { return !o.known; });
  return known;
}

namespace {

// The shape's box in its own frame (a mesh's vertices, a voxel file's grid).
Eigen::AlignedBox3d localBox(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Eigen::AlignedBox3d {
        using T = std::decay_t<decltype(s)>;
        Eigen::Vector3d half;
        if constexpr (std::is_same_v<T, BoxShape>) {
          half = 0.5 * s.size_m;
        } else if constexpr (std::is_same_v<T, SphereShape>) {
          half.setConstant(s.radius_m);
        } else if constexpr (std::is_same_v<T, CylinderShape>) {
          half = Eigen::Vector3d(s.radius_m, s.radius_m, 0.5 * s.height_m);
        } else if constexpr (std::is_same_v<T, MeshShape>) {
          return s.mesh->bounds();
        } else {
          return Eigen::AlignedBox3d(
              s.origin_m, s.origin_m + s.resolution_m * s.size_cells.template cast<double>());
        }
        return Eigen::AlignedBox3d(-half, half);
      },
      shape);
}

}  // namespace

Eigen::AlignedBox3d objectBox_W(const WorldObject& o) {
  const Eigen::AlignedBox3d local = localBox(o.shape);
  Eigen::AlignedBox3d box_W;
  for (int corner = 0; corner < 8; ++corner) {
    box_W.extend(o.X_WO * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  }
  return box_W;
}

World cropWorld(const World& world, const Eigen::AlignedBox2d& region) {
  World out;
  out.name = world.name;
  out.file = world.file;
  out.geo = world.geo;
  out.ground_height_m = world.ground_height_m;
  out.bounds = world.bounds;
  out.bounds.min_W.head<2>() = out.bounds.min_W.head<2>().cwiseMax(region.min());
  out.bounds.max_W.head<2>() = out.bounds.max_W.head<2>().cwiseMin(region.max());
  const Eigen::AlignedBox2d kept(out.bounds.min_W.head<2>(), out.bounds.max_W.head<2>());
  const auto meets = [&](const Eigen::AlignedBox3d& box_W) {
    return kept.intersects(Eigen::AlignedBox2d(box_W.min().head<2>(), box_W.max().head<2>()));
  };
  for (const WorldObject& o : world.objects) {
    if (meets(objectBox_W(o))) out.objects.push_back(o);
  }
  for (const PowerLine& l : world.power_lines) {
    Eigen::AlignedBox3d box_W(l.from_W, l.from_W);
    box_W.extend(l.to_W);
    for (const auto& conductor : l.conductor_points_W) {
      for (const Eigen::Vector3d& p_W : conductor) box_W.extend(p_W);
    }
    if (meets(box_W)) out.power_lines.push_back(l);
  }
  for (const LandingPad& p : world.landing_pads) {
    const Eigen::Vector3d half(0.5 * p.size_m.x(), 0.5 * p.size_m.y(), 0.0);
    if (meets(Eigen::AlignedBox3d(p.position_W - half, p.position_W + half))) {
      out.landing_pads.push_back(p);
    }
  }
  return out;
}

}  // namespace uavsim::sim
