#include "sim/mission/world_grid.h"

#include <atomic>
#include <cmath>

#include <unordered_map>

#include "planning/inflated_source.h"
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

// The layers whose cell centres are closer than inflation_m to the ground.
int groundBandLayers(const planning::GridGeometry& g, double ground_height_m, double inflation_m) {
  int layers = 0;
  while (layers < g.size().z() &&
         g.cellCenter_W({0, 0, layers}).z() - ground_height_m < inflation_m) {
    ++layers;
  }
  return layers;
}

// Whole layers are contiguous in the flat order.
void blockGroundBand(planning::OccupancyGrid& grid, double ground_height_m, double inflation_m) {
  const planning::GridGeometry& g = grid.geometry();
  const int64_t plane = int64_t{g.size().x()} * g.size().y();
  grid.setRangeOccupied(0, groundBandLayers(g, ground_height_m, inflation_m) * plane);
}

// A world's geometry as parts of a LazyOccupancy, each voxelised into any window with the
// voxelisers voxelizeWorld uses (so every window holds the cells voxelizeWorld marks there): an
// object, a capsule of a power line, a landing pad. A mesh or a voxel object is one part whose
// triangles or voxels are sorted by the chunks of the grid their cells meet, so that a window
// visits only its own.
class WorldParts final : public planning::OccupancyParts {
 public:
  WorldParts(const World& world, const planning::GridGeometry& g) : geometry_(g) {
    for (const WorldObject& o : world.objects) {
      std::visit([&](const auto& shape) { add(o.X_WO, shape); }, o.shape);
    }
    for (const PowerLine& line : world.power_lines) {
      for (const Capsule& c : line.capsules) {
        Part& p = newPart(Kind::kCapsule, planning::capsuleBounds_W(c.a_W, c.b_W, c.radius_m));
        p.a = c.a_W;
        p.b = c.b_W;
        p.radius = c.radius_m;
      }
    }
    for (const LandingPad& pad : world.landing_pads) {
      const Eigen::Isometry3d X_WO(Eigen::Translation3d(
          pad.position_W - Eigen::Vector3d(0, 0, 0.5 * LandingPad::kThickness_m)));
      add(X_WO, BoxShape{{pad.size_m.x(), pad.size_m.y(), LandingPad::kThickness_m}});
    }
  }

  const planning::GridGeometry& geometry() const override { return geometry_; }
  int64_t partCount() const override { return static_cast<int64_t>(parts_.size()); }
  std::pair<Eigen::Vector3i, Eigen::Vector3i> partCells(int64_t part) const override {
    const Part& p = parts_[static_cast<size_t>(part)];
    return {p.lo, p.hi};
  }

  void voxelize(int64_t part, planning::GridWindow& window) const override {
    const Part& p = parts_[static_cast<size_t>(part)];
    switch (p.kind) {
      case Kind::kBox:
        planning::voxelizeBox(window, p.X_WO, p.a);
        return;
      case Kind::kSphere:
        planning::voxelizeSphere(window, p.a, p.radius);
        return;
      case Kind::kCylinder:
        planning::voxelizeCylinder(window, p.X_WO, p.radius, p.height);
        return;
      case Kind::kCapsule:
        planning::voxelizeCapsule(window, p.a, p.b, p.radius);
        return;
      case Kind::kTriangles:
      case Kind::kLatticeVoxels:
      case Kind::kVoxelBoxes:
        break;
    }
    // The items in the window's chunks (an item in two of them is voxelised twice: the same).
    std::vector<Eigen::Vector3i> cells;
    const int shift = planning::LazyOccupancy::kChunkShift;
    for (int z = window.lo().z() >> shift; z <= window.hi().z() >> shift; ++z)
      for (int y = window.lo().y() >> shift; y <= window.hi().y() >> shift; ++y)
        for (int x = window.lo().x() >> shift; x <= window.hi().x() >> shift; ++x) {
          const auto bin = p.bins.find(chunkKey({x, y, z}));
          if (bin == p.bins.end()) continue;
          for (uint32_t i : bin->second) {
            if (p.kind == Kind::kTriangles) {
              const Eigen::Vector3i& t = p.mesh->triangles[i];
              planning::voxelizeTriangle(window, p.vertices_W[static_cast<size_t>(t[0])],
                                         p.vertices_W[static_cast<size_t>(t[1])],
                                         p.vertices_W[static_cast<size_t>(t[2])]);
            } else if (p.kind == Kind::kLatticeVoxels) {
              cells.push_back(p.voxels->cells[i]);
            } else {
              planning::voxelizeBox(window, voxelPose(p, p.voxels->cells[i]),
                                    Eigen::Vector3d::Constant(p.voxels->resolution_m));
            }
          }
        }
    if (!cells.empty()) planning::markVoxelCells(window, p.lattice, cells);
  }

 private:
  enum class Kind { kBox, kSphere, kCylinder, kCapsule, kTriangles, kLatticeVoxels, kVoxelBoxes };
  struct Part {
    Kind kind;
    Eigen::Vector3i lo, hi;  // lo > hi: no cell
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // box size in a
    double radius = 0.0, height = 0.0;
    std::shared_ptr<const TriangleMesh> mesh;
    std::vector<Eigen::Vector3d> vertices_W;
    std::shared_ptr<const VoxelShape> voxels;
    planning::GridGeometry lattice{Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i::Ones()};
    std::unordered_map<int64_t, std::vector<uint32_t>> bins;  // chunk -> items
  };

  int64_t chunkKey(const Eigen::Vector3i& chunk) const {
    const int shift = planning::LazyOccupancy::kChunkShift;
    const int64_t nx = (geometry_.size().x() >> shift) + 1,
                  ny = (geometry_.size().y() >> shift) + 1;
    return chunk.x() + nx * (chunk.y() + ny * chunk.z());
  }
  static Eigen::Isometry3d voxelPose(const Part& p, const Eigen::Vector3i& c) {
    Eigen::Isometry3d X_WC = p.X_WO;
    X_WC.translation() =
        p.X_WO * (p.voxels->origin_m +
                  p.voxels->resolution_m * (c.cast<double>() + Eigen::Vector3d::Constant(0.5)));
    return X_WC;
  }

  Part& newPart(Kind kind, const Eigen::AlignedBox3d& bounds_W) {
    Part& p = parts_.emplace_back();
    p.kind = kind;
    p.lo = Eigen::Vector3i::Ones();
    p.hi = Eigen::Vector3i::Zero();
    if (const auto range = geometry_.cellRange(bounds_W)) {
      p.lo = range->first;
      p.hi = range->second;
    }
    return p;
  }
  // Adds item i of a part, meeting the cells of bounds_W, to the bins of its chunks.
  void addItem(Part& p, uint32_t i, const Eigen::AlignedBox3d& bounds_W) {
    const auto range = geometry_.cellRange(bounds_W);
    if (!range) return;
    const int shift = planning::LazyOccupancy::kChunkShift;
    for (int z = range->first.z() >> shift; z <= range->second.z() >> shift; ++z)
      for (int y = range->first.y() >> shift; y <= range->second.y() >> shift; ++y)
        for (int x = range->first.x() >> shift; x <= range->second.x() >> shift; ++x) {
          p.bins[chunkKey({x, y, z})].push_back(i);
        }
    if ((p.lo.array() > p.hi.array()).any()) {
      p.lo = range->first;
      p.hi = range->second;
    } else {
      p.lo = p.lo.cwiseMin(range->first);
      p.hi = p.hi.cwiseMax(range->second);
    }
  }

  void add(const Eigen::Isometry3d& X_WO, const BoxShape& shape) {
    Part& p = newPart(Kind::kBox, planning::boxBounds_W(X_WO, shape.size_m));
    p.X_WO = X_WO;
    p.a = shape.size_m;
  }
  void add(const Eigen::Isometry3d& X_WO, const SphereShape& shape) {
    Part& p = newPart(Kind::kSphere, planning::sphereBounds_W(X_WO.translation(), shape.radius_m));
    p.a = X_WO.translation();
    p.radius = shape.radius_m;
  }
  void add(const Eigen::Isometry3d& X_WO, const CylinderShape& shape) {
    Part& p =
        newPart(Kind::kCylinder, planning::cylinderBounds_W(X_WO, shape.radius_m, shape.height_m));
    p.X_WO = X_WO;
    p.radius = shape.radius_m;
    p.height = shape.height_m;
  }
  void add(const Eigen::Isometry3d& X_WO, const MeshShape& shape) {
    Part& p = newPart(Kind::kTriangles, Eigen::AlignedBox3d());  // empty until items come
    p.mesh = shape.mesh;
    p.vertices_W.reserve(shape.mesh->vertices_m.size());
    for (const Eigen::Vector3d& v : shape.mesh->vertices_m) p.vertices_W.push_back(X_WO * v);
    for (size_t t = 0; t < p.mesh->triangles.size(); ++t) {
      const Eigen::Vector3i& tri = p.mesh->triangles[t];
      addItem(p, static_cast<uint32_t>(t),
              planning::triangleBounds_W(p.vertices_W[static_cast<size_t>(tri[0])],
                                         p.vertices_W[static_cast<size_t>(tri[1])],
                                         p.vertices_W[static_cast<size_t>(tri[2])]));
    }
  }
  void add(const Eigen::Isometry3d& X_WO, const VoxelShape& shape) {
    const bool lattice = sameLattice(geometry_, shape, X_WO);
    Part& p = newPart(lattice ? Kind::kLatticeVoxels : Kind::kVoxelBoxes, Eigen::AlignedBox3d());
    p.X_WO = X_WO;
    p.voxels = std::make_shared<const VoxelShape>(shape);
    p.lattice = planning::GridGeometry(X_WO.translation() + shape.origin_m, shape.resolution_m,
                                       shape.size_cells);
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * shape.resolution_m);
    for (size_t i = 0; i < shape.cells.size(); ++i) {
      const Eigen::Vector3i& c = shape.cells[i];
      // The voxel's own box: what markVoxelCells and voxelizeBox visit (or a superset).
      const Eigen::AlignedBox3d box =
          lattice ? p.lattice.cellBox_W(c) : planning::boxBounds_W(voxelPose(p, c), 2.0 * half);
      addItem(p, static_cast<uint32_t>(i), box);
    }
  }

  planning::GridGeometry geometry_;
  std::vector<Part> parts_;
};

}  // namespace

namespace {
// voxelizeWorld's calls in this process (worldVoxelizations).
std::atomic<std::int64_t> voxelizations{0};
}  // namespace

planning::OccupancyGrid voxelizeWorld(const World& world, double resolution_m) {
  voxelizations.fetch_add(1, std::memory_order_relaxed);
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

std::shared_ptr<const planning::LazyOccupancy> lazyWorldOccupancy(const World& world,
                                                                  double resolution_m) {
  const planning::GridGeometry g =
      planning::GridGeometry::fromBounds(world.bounds.min_W, world.bounds.max_W, resolution_m);
  return std::make_shared<const planning::LazyOccupancy>(
      std::make_shared<const WorldParts>(world, g));
}

LazyWorldGrid lazyWorldGrid(std::shared_ptr<const planning::LazyOccupancy> occupancy,
                            std::optional<double> ground_height_m, double inflation_m) {
  const planning::GridGeometry& g = occupancy->geometry();
  const double resolution_m = g.resolution_m();
  const int layers = ground_height_m ? groundBandLayers(g, *ground_height_m, inflation_m) : 0;
  planning::DistanceField distance(occupancy);
  planning::BrickGrid blocked(g, std::make_shared<const planning::InflatedSource>(
                                     occupancy, inflation_m + 0.5 * resolution_m, layers));
  return {std::move(occupancy), std::move(distance), std::move(blocked)};
}

LazyWorldGrid buildLazyWorldGrid(const World& world, double resolution_m, double inflation_m) {
  return lazyWorldGrid(lazyWorldOccupancy(world, resolution_m), world.ground_height_m, inflation_m);
}

WorldGrid buildWorldGrid(planning::OccupancyGrid occupied, std::optional<double> ground_height_m,
                         double inflation_m) {
  // The field serves the inflation and the smoother's queries along the path. When stamping the
  // inflation ball around every occupied cell is cheap, the field is answered on demand (the
  // same values bit for bit) and the grid is never transformed whole.
  const double inflate_m = inflation_m + 0.5 * occupied.geometry().resolution_m();
  const bool on_demand = planning::DistanceField::stampingIsCheaper(occupied.occupiedCount(),
                                                                    inflate_m, occupied.geometry());
  planning::DistanceField distance(occupied, on_demand
                                                 ? planning::DistanceField::Storage::kOnDemand
                                                 : planning::DistanceField::Storage::kAutomatic);
  planning::OccupancyGrid blocked = distance.inflate(inflate_m);
  if (ground_height_m) blockGroundBand(blocked, *ground_height_m, inflation_m);
  return {std::move(occupied), std::move(distance), std::move(blocked)};
}

WorldGrid buildWorldGrid(const World& world, double resolution_m, double inflation_m) {
  return buildWorldGrid(voxelizeWorld(world, resolution_m), world.ground_height_m, inflation_m);
}

std::int64_t worldVoxelizations() { return voxelizations.load(std::memory_order_relaxed); }

}  // namespace uavsim::sim
