#include "planning/lazy_occupancy.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "planning/brick_grid.h"
#include "planning/distance_field.h"
#include "planning/inflated_source.h"
#include "planning/voxelize.h"

namespace uavsim::planning {
namespace {

// Random solids, each a part, voxelised with the same functions into a window or a whole grid.
class RandomParts final : public OccupancyParts {
 public:
  struct Shape {
    int kind;  // 0 box, 1 sphere, 2 capsule, 3 cylinder
    Eigen::Isometry3d X;
    Eigen::Vector3d a, b;
    double r;
  };

  RandomParts(const GridGeometry& g, int count, std::mt19937& rng) : geometry_(g) {
    const Eigen::Vector3d extent = g.max_W() - g.origin_W();
    std::uniform_real_distribution<> u(0.0, 1.0);
    const auto point = [&] {
      return Eigen::Vector3d(g.origin_W() +
                             extent.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng))));
    };
    for (int i = 0; i < count; ++i) {
      Shape s;
      s.kind = i % 4;
      s.X = Eigen::Isometry3d::Identity();
      if (u(rng) < 0.5) {
        s.X.linear() =
            Eigen::AngleAxisd(6.28 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized())
                .toRotationMatrix();
      }
      s.X.translation() = point();
      s.a = point();
      s.b = s.a + Eigen::Vector3d(u(rng), u(rng), u(rng)) * 6.0;
      s.r = 0.2 + 2.0 * u(rng);
      shapes_.push_back(s);
    }
  }
  const GridGeometry& geometry() const override { return geometry_; }
  int64_t partCount() const override { return static_cast<int64_t>(shapes_.size()); }
  std::pair<Eigen::Vector3i, Eigen::Vector3i> partCells(int64_t p) const override {
    const Shape& s = shapes_[static_cast<size_t>(p)];
    Eigen::AlignedBox3d box;
    switch (s.kind) {
      case 0:
        box = boxBounds_W(s.X, Eigen::Vector3d::Constant(2 * s.r) + Eigen::Vector3d(1, 0, 0));
        break;
      case 1:
        box = sphereBounds_W(s.a, s.r);
        break;
      case 2:
        box = capsuleBounds_W(s.a, s.b, s.r);
        break;
      default:
        box = cylinderBounds_W(s.X, s.r, 3 * s.r);
    }
    const auto range = geometry_.cellRange(box);
    if (!range) return {Eigen::Vector3i::Ones(), Eigen::Vector3i::Zero()};
    return *range;
  }
  template <typename Grid>
  void voxelizeInto(int64_t p, Grid& grid) const {
    const Shape& s = shapes_[static_cast<size_t>(p)];
    switch (s.kind) {
      case 0:
        voxelizeBox(grid, s.X, Eigen::Vector3d::Constant(2 * s.r) + Eigen::Vector3d(1, 0, 0));
        break;
      case 1:
        voxelizeSphere(grid, s.a, s.r);
        break;
      case 2:
        voxelizeCapsule(grid, s.a, s.b, s.r);
        break;
      default:
        voxelizeCylinder(grid, s.X, s.r, 3 * s.r);
    }
  }
  void voxelize(int64_t p, GridWindow& window) const override { voxelizeInto(p, window); }
  OccupancyGrid dense() const {
    OccupancyGrid grid(geometry_);
    for (int64_t p = 0; p < partCount(); ++p) voxelizeInto(p, grid);
    return grid;
  }

 private:
  GridGeometry geometry_;
  std::vector<Shape> shapes_;
};

GridGeometry oddGrid() {
  // Not a whole number of chunks or bricks, not at the origin, not 1 m.
  return GridGeometry(Eigen::Vector3d(-3.1, 2.2, 0.4), 0.7, Eigen::Vector3i(41, 35, 23));
}

TEST(LazyOccupancyTest, EveryCellAsTheWholeGridAndWindowsAsWell) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 6; ++trial) {
    const auto parts = std::make_shared<const RandomParts>(oddGrid(), 3 + 2 * trial, rng);
    const OccupancyGrid dense = parts->dense();
    const LazyOccupancy lazy(parts);
    const Eigen::Vector3i& n = dense.size();
    std::vector<uint8_t> all(static_cast<size_t>(dense.cellCount()), 0);
    lazy.fill({0, 0, 0}, n - Eigen::Vector3i::Ones(), all.data());
    ASSERT_TRUE(std::equal(all.begin(), all.end(), dense.data().begin())) << "trial " << trial;
    // A window the voxelisers write directly, anywhere.
    for (int w = 0; w < 5; ++w) {
      Eigen::Vector3i lo, hi;
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::uniform_int_distribution<>(-2, n[a] - 1)(rng);
        hi[a] = lo[a] + std::uniform_int_distribution<>(0, 12)(rng);
      }
      GridWindow window(oddGrid(), lo, hi);
      for (int64_t p = 0; p < parts->partCount(); ++p) parts->voxelize(p, window);
      Eigen::Vector3i c;
      for (c.z() = window.lo().z(); c.z() <= window.hi().z(); ++c.z())
        for (c.y() = window.lo().y(); c.y() <= window.hi().y(); ++c.y())
          for (c.x() = window.lo().x(); c.x() <= window.hi().x(); ++c.x()) {
            ASSERT_EQ(window.occupied(c), dense.occupied(c)) << c.transpose();
            ASSERT_EQ(lazy.occupied(c), dense.occupied(c)) << c.transpose();
          }
    }
    EXPECT_EQ(lazy.anyOccupied(), dense.occupiedCount() > 0);
  }
}

TEST(LazyOccupancyTest, DistancesAreTheDenseFieldsBitForBit) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 4; ++trial) {
    const auto parts = std::make_shared<const RandomParts>(oddGrid(), 2 + 3 * trial, rng);
    const OccupancyGrid dense = parts->dense();
    const DistanceField reference(dense, DistanceField::Storage::kDense);
    const DistanceField lazy(std::make_shared<const LazyOccupancy>(parts));
    ASSERT_EQ(lazy.hasObstacles(), reference.hasObstacles());
    EXPECT_FALSE(lazy.dense());
    Eigen::Vector3i c;
    for (c.z() = 0; c.z() < dense.size().z(); ++c.z())
      for (c.y() = 0; c.y() < dense.size().y(); ++c.y())
        for (c.x() = 0; c.x() < dense.size().x(); ++c.x()) {
          ASSERT_EQ(lazy.squaredDistance_cells(c), reference.squaredDistance_cells(c))
              << c.transpose();
        }
    std::uniform_real_distribution<> u(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector3d p =
          oddGrid().origin_W() + (oddGrid().max_W() - oddGrid().origin_W())
                                     .cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
      ASSERT_EQ(lazy.interpolate_m(p), reference.interpolate_m(p));
      ASSERT_EQ(lazy.gradient(p), reference.gradient(p));
    }
  }
}

TEST(LazyOccupancyTest, TheInflatedGridIsDistanceFieldInflateWithTheGroundLayers) {
  std::mt19937 rng(3);
  for (double radius : {0.0, 0.7, 1.0, 1.6, 2.45}) {
    const auto parts = std::make_shared<const RandomParts>(oddGrid(), 7, rng);
    const OccupancyGrid dense = parts->dense();
    OccupancyGrid expected = DistanceField(dense, DistanceField::Storage::kDense).inflate(radius);
    const int layers = 2;
    const int64_t plane = int64_t{dense.size().x()} * dense.size().y();
    expected.setRangeOccupied(0, layers * plane);
    const BrickGrid bricks(dense.geometry(),
                           std::make_shared<const InflatedSource>(
                               std::make_shared<const LazyOccupancy>(parts), radius, layers));
    const OccupancyGrid got = bricks.toOccupancyGrid();
    EXPECT_TRUE(std::equal(got.data().begin(), got.data().end(), expected.data().begin()))
        << "radius " << radius;
  }
}

TEST(LazyOccupancyTest, AKilometreOfEmptyAirIsComputedOnlyWhereAsked) {
  // 2000 x 2000 x 200 cells (8e8) with one small sphere in a corner.
  class OneSphere final : public OccupancyParts {
   public:
    const GridGeometry& geometry() const override { return g_; }
    int64_t partCount() const override { return 1; }
    std::pair<Eigen::Vector3i, Eigen::Vector3i> partCells(int64_t) const override {
      return *g_.cellRange(sphereBounds_W(center_, 1.5));
    }
    void voxelize(int64_t, GridWindow& w) const override { voxelizeSphere(w, center_, 1.5); }

   private:
    GridGeometry g_{Eigen::Vector3d::Zero(), 1.0, Eigen::Vector3i(2000, 2000, 200)};
    Eigen::Vector3d center_{10.5, 10.5, 10.5};
  };
  const auto occupancy = std::make_shared<const LazyOccupancy>(std::make_shared<OneSphere>());
  const DistanceField field(occupancy);
  // A cell far from it: exact, and the far chunks never computed.
  const Eigen::Vector3i far(1900, 1800, 150);
  const Eigen::Vector3i nearest(11, 11, 11);  // the sphere occupies cells 9 to 11
  EXPECT_EQ(field.squaredDistance_cells(far), (far - nearest).cast<double>().squaredNorm());
  EXPECT_LE(occupancy->chunksComputed(), 8);
  EXPECT_LT(occupancy->bytes(), 10'000'000);  // the chunk table: 4 bytes a chunk (2e5 chunks)
}

}  // namespace
}  // namespace uavsim::planning
