#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"
#include "planning/lazy_occupancy.h"
#include "planning/nearest_occupied.h"
#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// Exact Euclidean distance transform of an occupancy grid: for every cell, the distance from its
// centre to the centre of the nearest occupied cell, in metres (0 on occupied cells, +infinity
// everywhere when nothing is occupied, and then nothing is stored). Computed by Felzenszwalb and
// Huttenlocher's separable lower-envelope algorithm ("Distance Transforms of Sampled Functions",
// 2012) on squared distances in cell units, one pass per axis, O(cells); stored as exact integer
// squared distances (in float, exact up to 2^24, i.e. 4096 cells) so inflation compares exactly.
//
// A large grid (more than kDenseMaxCells cells) is not transformed at once: each value is
// computed when asked, exactly, by NearestOccupied, and inflate() stamps the inflation ball around
// the occupied cells that border free space. The values are the same bit for bit (tested), so
// the set-up of a large world with a few objects costs its objects, not its volume.
//
// Clearance it certifies: a point at a cell centre with field distance d is at least
// d - resolution * sqrt(3) / 2 from any geometry, because geometry that occupies a cell lies
// within half a cell diagonal of that cell's centre.
class DistanceField {
 public:
  // Every value computed at construction (O(cells) time, 4 bytes a cell), or each when asked
  // (time and memory of the occupied cells). kAutomatic: dense up to kDenseMaxCells cells.
  enum class Storage { kAutomatic, kDense, kOnDemand };
  static constexpr int64_t kDenseMaxCells = int64_t{1} << 22;

  explicit DistanceField(const OccupancyGrid& grid, Storage storage = Storage::kAutomatic);
  // The field of an occupancy computed by chunk where asked: each value computed when asked, as
  // on demand (the same values bit for bit), and only the chunks near the queries computed.
  explicit DistanceField(std::shared_ptr<const LazyOccupancy> occupancy);

  // Whether stamping the inflation ball of radius_m around `cells` cells of the grid costs less
  // than four passes over it: then an on-demand field inflates by stamping around its border
  // (at most its occupied cells) instead of transforming the grid.
  static bool stampingIsCheaper(int64_t cells, double radius_m, const GridGeometry& geometry);

  const GridGeometry& geometry() const { return geometry_; }
  // False when the grid had no occupied cell (every distance is +infinity).
  bool hasObstacles() const { return has_obstacles_; }
  // True when every value was computed at construction.
  bool dense() const { return nearest_ == nullptr && lazy_ == nullptr; }

  // Squared distance in cell units (an integer) of a cell inside the grid (asserted).
  double squaredDistance_cells(const Eigen::Vector3i& cell) const {
    if (!has_obstacles_) return kInfinity;
    if (nearest_) return onDemand(cell);
    if (lazy_) return static_cast<float>(lazy_->squaredDistance_cells(cell));
    return sq_cells_[geometry_.flatIndex(cell)];
  }
  double distance_m(const Eigen::Vector3i& cell) const {
    return std::sqrt(squaredDistance_cells(cell)) * geometry_.resolution_m();
  }
  double distanceAt_m(int64_t flat_index) const {
    if (!has_obstacles_) return kInfinity;
    if (nearest_ || lazy_) return distance_m(geometry_.cellFromFlat(flat_index));
    return std::sqrt(static_cast<double>(sq_cells_[flat_index])) * geometry_.resolution_m();
  }

  // Trilinear interpolation of the distance between cell centres, in metres. Points beyond the
  // outermost cell centres take the value at the nearest point of that centre lattice.
  double interpolate_m(const Eigen::Vector3d& p_W) const;
  // Gradient of the same trilinear interpolant (dimensionless, metres per metre); zero along an
  // axis where p_W is clamped, and zero everywhere without obstacles.
  Eigen::Vector3d gradient(const Eigen::Vector3d& p_W) const;

  // The grid a planner searches: a cell is blocked when it is occupied or its distance is
  // strictly below radius_m (pass safety_radius + vehicle_radius). So radius 0 keeps exactly
  // the occupied cells, and radius R blocks every cell whose centre is closer than R to an
  // occupied cell's centre: R = 1 res blocks nothing more, R = 1.01 res adds the 6 face
  // neighbours, R = 1.5 res adds the 18 face and edge neighbours, R = 1.8 res all 26.
  // A path through the centres of unblocked cells then keeps at least
  // R - resolution * sqrt(3) / 2 from the geometry. Throws std::invalid_argument for a radius
  // that is negative or not finite.
  OccupancyGrid inflate(double radius_m) const;

  // The offsets inflate(radius_m) blocks around an occupied cell (the cell itself included):
  // squared cell distances up to the largest integer strictly below (radius / resolution)^2.
  static std::vector<Eigen::Vector3i> inflationBall(double radius_m, double resolution_m);

 private:
  // The stored value's precision (float) for a value computed on demand.
  double onDemand(const Eigen::Vector3i& cell) const {
    return static_cast<float>(nearest_->squaredDistance_cells(cell));
  }
  // Corner lookup for interpolation: the lower lattice index and weight per axis.
  void lattice(const Eigen::Vector3d& p_W, Eigen::Vector3i* i0, Eigen::Vector3i* i1,
               Eigen::Vector3d* t, Eigen::Vector3i* clamped) const;

  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  GridGeometry geometry_;
  std::vector<float> sq_cells_;  // dense only; empty without obstacles
  bool has_obstacles_ = false;
  std::shared_ptr<const NearestOccupied> nearest_;  // on demand only, with obstacles
  std::shared_ptr<const LazyOccupancy> lazy_;       // of a lazy occupancy, with obstacles
};

}  // namespace uavsim::planning
