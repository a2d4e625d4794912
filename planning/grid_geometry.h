#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace uavsim::planning {

// The lattice of a dense 3D grid: where it is, how fine it is, how many cells it has.
// Cell (i, j, k) spans origin + resolution * ([i, i+1] x [j, j+1] x [k, k+1]) in the world
// frame W; its centre is origin + resolution * (i + 1/2, j + 1/2, k + 1/2). Flat indices run
// x fastest: i + nx * (j + ny * k). Cells are Eigen::Vector3i; a cell outside the grid is a
// valid value that contains() rejects.
class GridGeometry {
 public:
  // Throws std::invalid_argument unless resolution_m is finite and > 0, origin is finite and
  // every size is >= 1 with the total cell count below 2^31.
  GridGeometry(const Eigen::Vector3d& origin_W, double resolution_m,
               const Eigen::Vector3i& size_cells);

  // The grid that covers the box [min_W, max_W]: origin min_W and ceil(extent / resolution)
  // cells per axis (an extent that is a whole number of cells, up to 1e-9 cell of rounding,
  // gets exactly that many). Throws std::invalid_argument when max_W <= min_W on any axis.
  static GridGeometry fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                 double resolution_m);

  const Eigen::Vector3d& origin_W() const { return origin_W_; }
  double resolution_m() const { return resolution_m_; }
  const Eigen::Vector3i& size() const { return size_; }
  int64_t cellCount() const { return int64_t{size_.x()} * size_.y() * size_.z(); }
  // The far corner origin + resolution * size.
  Eigen::Vector3d max_W() const { return origin_W_ + resolution_m_ * size_.cast<double>(); }
  Eigen::AlignedBox3d bounds_W() const { return {origin_W_, max_W()}; }

  bool contains(const Eigen::Vector3i& cell) const {
    return (cell.array() >= 0).all() && (cell.array() < size_.array()).all();
  }
  // Flat index of a cell inside the grid (asserted).
  int64_t flatIndex(const Eigen::Vector3i& cell) const;
  Eigen::Vector3i cellFromFlat(int64_t index) const;

  // The cell whose half-open span [i, i+1) contains p_W, computed by floor; may be outside the
  // grid (check with contains()), in which case each index is clamped to -1 or size so that far
  // points (and NaN, which maps to -1) stay representable.
  Eigen::Vector3i cellOf(const Eigen::Vector3d& p_W) const;
  // The grid cell containing p_W when p_W lies in the closed bounds, else nullopt. A point on
  // the far face (e.g. the corner max_W()) belongs to the last cell, so a mission goal written
  // on the boundary of the flyable volume is inside.
  std::optional<Eigen::Vector3i> cellContaining(const Eigen::Vector3d& p_W) const;
  Eigen::Vector3d cellCenter_W(const Eigen::Vector3i& cell) const;
  Eigen::AlignedBox3d cellBox_W(const Eigen::Vector3i& cell) const;

  // The range of cells [lo, hi] (inclusive, clipped to the grid) whose closed boxes meet the
  // closed box `box_W`; nullopt when none does. Voxelisers visit only these cells.
  std::optional<std::pair<Eigen::Vector3i, Eigen::Vector3i>> cellRange(
      const Eigen::AlignedBox3d& box_W) const;

  bool operator==(const GridGeometry& other) const;

 private:
  Eigen::Vector3d origin_W_;
  double resolution_m_;
  Eigen::Vector3i size_;
};

}  // namespace uavsim::planning
