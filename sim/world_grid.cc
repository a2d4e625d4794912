#include "sim/world_grid.h"

#include <cmath>

#include "planning/voxelize.h"

namespace uavsim::sim {
namespace {

void voxelizeTransformedMesh(planning::OccupancyGrid& grid, const TriangleMesh& mesh,
                             const Eigen::Isometry3d& X_WO) {
  std::vector<Eigen::Vector3d> vertices_W;
  vertices_W.reserve(mesh.vertices_m.size());
  for (const Eigen::Vector3d& v : mesh.vertices_m) vertices_W.push_back(X_WO * v);
  planning::voxelizeMesh(grid, vertices_W, mesh.triangles);
}

bool sameLattice(const planning::GridGeometry& grid, const VoxelShape& v,
                 const Eigen::Isometry3d& X_WO) {
  if (!X_WO.linear().isIdentity(0.0) || v.resolution_m != grid.resolution_m()) return false;
  const Eigen::Vector3d offset_cells =
      (X_WO.translation() + v.origin_m - grid.origin_W()) / grid.resolution_m();
  return (offset_cells - offset_cells.array().round().matrix()).cwiseAbs().maxCoeff() < 1e-9;
}

void voxelizeVoxels(planning::OccupancyGrid& grid, const VoxelShape& v,
                    const Eigen::Isometry3d& X_WO) {
  if (sameLattice(grid.geometry(), v, X_WO)) {
    const planning::GridGeometry lattice(X_WO.translation() + v.origin_m, v.resolution_m,
                                         v.size_cells);
    planning::markVoxelCells(grid, lattice, v.cells);
    return;
  }
  // Another lattice: every occupied cell is a box.
  for (const Eigen::Vector3i& c : v.cells) {
    Eigen::Isometry3d X_WC = X_WO;
    X_WC.translation() =
        X_WO * (v.origin_m + v.resolution_m * (c.cast<double>() + Eigen::Vector3d::Constant(0.5)));
    planning::voxelizeBox(grid, X_WC, Eigen::Vector3d::Constant(v.resolution_m));
  }
}

// The layers whose cell centres are closer than inflation_m to the ground: whole layers are
// contiguous in the flat order.
void blockGroundBand(planning::OccupancyGrid& grid, double ground_height_m, double inflation_m) {
  const planning::GridGeometry& g = grid.geometry();
  const int64_t plane = int64_t{g.size().x()} * g.size().y();
  int layers = 0;
  while (layers < g.size().z() &&
         g.cellCenter_W({0, 0, layers}).z() - ground_height_m < inflation_m) {
    ++layers;
  }
  grid.setRangeOccupied(0, layers * plane);
}

}  // namespace

planning::OccupancyGrid voxelizeWorld(const World& world, double resolution_m) {
  planning::OccupancyGrid grid =
      planning::OccupancyGrid::fromBounds(world.bounds.min_W, world.bounds.max_W, resolution_m);
  for (const WorldObject& o : world.objects) {
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<T, BoxShape>) {
            planning::voxelizeBox(grid, o.X_WO, shape.size_m);
          } else if constexpr (std::is_same_v<T, SphereShape>) {
            planning::voxelizeSphere(grid, o.X_WO.translation(), shape.radius_m);
          } else if constexpr (std::is_same_v<T, CylinderShape>) {
            planning::voxelizeCylinder(grid, o.X_WO, shape.radius_m, shape.height_m);
          } else if constexpr (std::is_same_v<T, MeshShape>) {
            voxelizeTransformedMesh(grid, *shape.mesh, o.X_WO);
          } else {
            voxelizeVoxels(grid, shape, o.X_WO);
          }
        },
        o.shape);
  }
  for (const PowerLine& line : world.power_lines) {
    for (const Capsule& c : line.capsules)
      planning::voxelizeCapsule(grid, c.a_W, c.b_W, c.radius_m);
  }
  for (const LandingPad& pad : world.landing_pads) {
    const Eigen::Isometry3d X_WO(Eigen::Translation3d(
        pad.position_W - Eigen::Vector3d(0, 0, 0.5 * LandingPad::kThickness_m)));
    planning::voxelizeBox(grid, X_WO, {pad.size_m.x(), pad.size_m.y(), LandingPad::kThickness_m});
  }
  return grid;
}

planning::OccupancyGrid groundBand(const planning::GridGeometry& g,
                                   std::optional<double> ground_height_m, double inflation_m) {
  planning::OccupancyGrid band(g);
  if (ground_height_m) blockGroundBand(band, *ground_height_m, inflation_m);
  return band;
}

WorldGrid buildWorldGrid(const World& world, double resolution_m, double inflation_m) {
  planning::OccupancyGrid occupied = voxelizeWorld(world, resolution_m);
  // The field serves the inflation and the smoother's queries along the path. When stamping the
  // inflation ball around every occupied cell is cheap, the field is answered on demand (the
  // same values bit for bit) and the grid is never transformed whole.
  const double inflate_m = inflation_m + 0.5 * resolution_m;
  const bool on_demand = planning::DistanceField::stampingIsCheaper(occupied.occupiedCount(),
                                                                    inflate_m, occupied.geometry());
  planning::DistanceField distance(occupied, on_demand
                                                 ? planning::DistanceField::Storage::kOnDemand
                                                 : planning::DistanceField::Storage::kAutomatic);
  planning::OccupancyGrid blocked = distance.inflate(inflate_m);
  if (world.ground_height_m) blockGroundBand(blocked, *world.ground_height_m, inflation_m);
  return {std::move(occupied), std::move(distance), std::move(blocked)};
}

}  // namespace uavsim::sim
