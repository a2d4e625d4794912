#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planning/grid_geometry.h"

namespace uavsim::planning {

// A box of cells [lo, hi] of a grid's lattice (clipped to the grid), one byte a cell, x fastest:
// what a voxeliser marks when only part of a grid is wanted (a block of a large world, computed
// where a search goes). The cells keep the whole grid's geometry, so a voxeliser computes each
// cell's box exactly as for the whole grid and marks exactly the cells it would mark there.
class GridWindow {
 public:
  GridWindow(const GridGeometry& geometry, const Eigen::Vector3i& lo, const Eigen::Vector3i& hi)
      : geometry_(geometry),
        lo_(lo.cwiseMax(0)),
        hi_(hi.cwiseMin(geometry.size() - Eigen::Vector3i::Ones())) {
    const Eigen::Vector3i n = (hi_ - lo_ + Eigen::Vector3i::Ones()).cwiseMax(0);
    extent_ = n;
    cells_.assign(static_cast<size_t>(int64_t{n.x()} * n.y() * n.z()), 0);
  }

  const GridGeometry& geometry() const { return geometry_; }
  const Eigen::Vector3i& lo() const { return lo_; }
  const Eigen::Vector3i& hi() const { return hi_; }
  bool empty() const { return cells_.empty(); }
  bool contains(const Eigen::Vector3i& c) const {
    return (c.array() >= lo_.array()).all() && (c.array() <= hi_.array()).all();
  }
  // Index of a cell inside the window in cells().
  int64_t index(const Eigen::Vector3i& c) const {
    return (c.x() - lo_.x()) +
           int64_t{extent_.x()} * ((c.y() - lo_.y()) + int64_t{extent_.y()} * (c.z() - lo_.z()));
  }
  bool occupied(const Eigen::Vector3i& c) const { return cells_[static_cast<size_t>(index(c))]; }
  void setOccupied(const Eigen::Vector3i& c) { cells_[static_cast<size_t>(index(c))] = 1; }
  // Clips [lo, hi] to the window; false when nothing is left.
  bool clip(Eigen::Vector3i& lo, Eigen::Vector3i& hi) const {
    lo = lo.cwiseMax(lo_);
    hi = hi.cwiseMin(hi_);
    return (lo.array() <= hi.array()).all();
  }
  const std::vector<uint8_t>& cells() const { return cells_; }

 private:
  GridGeometry geometry_;
  Eigen::Vector3i lo_, hi_, extent_;
  std::vector<uint8_t> cells_;
};

}  // namespace uavsim::planning
