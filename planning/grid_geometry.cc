#include "planning/grid_geometry.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace uavsim::planning {

GridGeometry::GridGeometry(const Eigen::Vector3d& origin_W, double resolution_m,
                           const Eigen::Vector3i& size_cells)
    : origin_W_(origin_W), resolution_m_(resolution_m), size_(size_cells) {
  if (!(std::isfinite(resolution_m) && resolution_m > 0)) {
    std::ostringstream msg;
    msg << "grid resolution must be a positive number of metres, got " << resolution_m;
    throw std::invalid_argument(msg.str());
  }
  if (!origin_W.allFinite()) {
    throw std::invalid_argument("grid origin must be finite");
  }
  if ((size_cells.array() < 1).any()) {
    std::ostringstream msg;
    msg << "grid size must be at least 1 cell on every axis, got [" << size_cells.transpose()
        << "]";
    throw std::invalid_argument(msg.str());
  }
  if (cellCount() > std::numeric_limits<int32_t>::max()) {
    std::ostringstream msg;
    msg << "grid of [" << size_cells.transpose() << "] cells is too large (at most 2^31 - 1 "
        << "cells); use a coarser resolution or smaller bounds";
    throw std::invalid_argument(msg.str());
  }
}

GridGeometry GridGeometry::fromBounds(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                                      double resolution_m) {
  if (!(min_W.allFinite() && max_W.allFinite()) || ((max_W - min_W).array() <= 0).any()) {
    std::ostringstream msg;
    msg << "grid bounds need max > min on every axis, got min [" << min_W.transpose() << "] max ["
        << max_W.transpose() << "]";
    throw std::invalid_argument(msg.str());
  }
  if (!(std::isfinite(resolution_m) && resolution_m > 0)) {
    std::ostringstream msg;
    msg << "grid resolution must be a positive number of metres, got " << resolution_m;
    throw std::invalid_argument(msg.str());
  }
  Eigen::Vector3i size;
  for (int a = 0; a < 3; ++a) {
    // The tolerance keeps 100 m / 0.1 m at 1000 cells instead of 1001.
    const double cells = (max_W[a] - min_W[a]) / resolution_m;
    const double rounded = std::ceil(cells - 1e-9);
    if (rounded > std::numeric_limits<int32_t>::max()) {
      throw std::invalid_argument("grid bounds too large for the resolution; use a coarser one");
    }
    size[a] = std::max(1, static_cast<int>(rounded));
  }
  return GridGeometry(min_W, resolution_m, size);
}

int64_t GridGeometry::flatIndex(const Eigen::Vector3i& cell) const {
  assert(contains(cell));
  return cell.x() + int64_t{size_.x()} * (cell.y() + int64_t{size_.y()} * cell.z());
}

Eigen::Vector3i GridGeometry::cellFromFlat(int64_t index) const {
  assert(index >= 0 && index < cellCount());
  const int64_t plane = int64_t{size_.x()} * size_.y();
  const int k = static_cast<int>(index / plane);
  const int64_t rest = index - k * plane;
  const int j = static_cast<int>(rest / size_.x());
  const int i = static_cast<int>(rest - int64_t{j} * size_.x());
  return {i, j, k};
}

Eigen::Vector3i GridGeometry::cellOf(const Eigen::Vector3d& p_W) const {
  Eigen::Vector3i cell;
  for (int a = 0; a < 3; ++a) {
    // Clamp before the cast so a far-away point (or NaN) cannot overflow int.
    const double c = std::floor((p_W[a] - origin_W_[a]) / resolution_m_);
    cell[a] = !(c >= 0) ? -1 : c >= size_[a] ? size_[a] : static_cast<int>(c);
  }
  return cell;
}

std::optional<Eigen::Vector3i> GridGeometry::cellContaining(const Eigen::Vector3d& p_W) const {
  if (!p_W.allFinite()) return std::nullopt;
  const Eigen::Vector3d hi = max_W();
  if ((p_W.array() < origin_W_.array()).any() || (p_W.array() > hi.array()).any()) {
    return std::nullopt;
  }
  Eigen::Vector3i cell = cellOf(p_W);
  cell = cell.cwiseMin(size_ - Eigen::Vector3i::Ones()).cwiseMax(Eigen::Vector3i::Zero());
  return cell;
}

Eigen::Vector3d GridGeometry::cellCenter_W(const Eigen::Vector3i& cell) const {
  return origin_W_ + resolution_m_ * (cell.cast<double>().array() + 0.5).matrix();
}

Eigen::AlignedBox3d GridGeometry::cellBox_W(const Eigen::Vector3i& cell) const {
  const Eigen::Vector3d lo = origin_W_ + resolution_m_ * cell.cast<double>();
  const Eigen::Vector3d hi =
      origin_W_ + resolution_m_ * (cell + Eigen::Vector3i::Ones()).cast<double>();
  return {lo, hi};
}

std::optional<std::pair<Eigen::Vector3i, Eigen::Vector3i>> GridGeometry::cellRange(
    const Eigen::AlignedBox3d& box_W) const {
  if (box_W.isEmpty() || !box_W.min().allFinite() || !box_W.max().allFinite()) {
    return std::nullopt;
  }
  Eigen::Vector3i lo, hi;
  for (int a = 0; a < 3; ++a) {
    const double fmin = (box_W.min()[a] - origin_W_[a]) / resolution_m_;
    const double fmax = (box_W.max()[a] - origin_W_[a]) / resolution_m_;
    // Cell i touches [fmin, fmax] when i <= fmax and i + 1 >= fmin.
    const double l = std::max(0.0, std::ceil(fmin) - 1.0);
    const double h = std::min(static_cast<double>(size_[a] - 1), std::floor(fmax));
    if (l > h) return std::nullopt;
    lo[a] = static_cast<int>(l);
    hi[a] = static_cast<int>(h);
  }
  return std::make_pair(lo, hi);
}

bool GridGeometry::operator==(const GridGeometry& other) const {
  return origin_W_ == other.origin_W_ && resolution_m_ == other.resolution_m_ &&
         size_ == other.size_;
}

}  // namespace uavsim::planning
