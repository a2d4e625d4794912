#include "planning/line_of_sight.h"

#include <cstdint>
#include <cstdlib>

namespace uavsim::planning {
namespace {

// Calls visit(cell) for every cell of the supercover of [a, b] and stops early, returning false,
// as soon as visit returns false.
template <typename Visit>
bool traverse(const Eigen::Vector3i& a, const Eigen::Vector3i& b, const Visit& visit) {
  const Eigen::Vector3i d = b - a;
  const Eigen::Vector3i step = d.cwiseSign();
  const Eigen::Vector3i span = d.cwiseAbs();
  // From a centre the segment crosses its n-th plane on axis i at t = (2n + 1) / (2 span_i);
  // compare crossing times as fractions, exactly.
  Eigen::Vector3i crossed = Eigen::Vector3i::Zero();
  Eigen::Vector3i cell = a;
  if (!visit(cell)) return false;
  while (cell != b) {
    int axes = 0;  // bit set of the axes crossed next, together
    int best = -1;
    for (int i = 0; i < 3; ++i) {
      if (crossed[i] >= span[i]) continue;
      if (best < 0) {
        best = i;
        axes = 1 << i;
        continue;
      }
      const int64_t lhs = int64_t{2 * crossed[i] + 1} * span[best];
      const int64_t rhs = int64_t{2 * crossed[best] + 1} * span[i];
      if (lhs < rhs) {
        best = i;
        axes = 1 << i;
      } else if (lhs == rhs) {
        axes |= 1 << i;
      }
    }
    // Through an edge or a corner: the cells beside it are touched too.
    for (int sub = (axes - 1) & axes; sub != 0; sub = (sub - 1) & axes) {
      Eigen::Vector3i side = cell;
      for (int i = 0; i < 3; ++i) {
        if (sub & (1 << i)) side[i] += step[i];
      }
      if (!visit(side)) return false;
    }
    for (int i = 0; i < 3; ++i) {
      if (axes & (1 << i)) {
        cell[i] += step[i];
        ++crossed[i];
      }
    }
    if (!visit(cell)) return false;
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3i> supercover(const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  std::vector<Eigen::Vector3i> cells;
  traverse(a, b, [&](const Eigen::Vector3i& c) {
    cells.push_back(c);
    return true;
  });
  return cells;
}

namespace {

template <typename Grid>
std::vector<Eigen::Vector3i> shortcut(const Grid& grid, const std::vector<Eigen::Vector3i>& path) {
  if (path.size() <= 2) return path;
  std::vector<Eigen::Vector3i> out{path.front()};
  size_t anchor = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const bool last = i + 1 == path.size();
    if (!last && lineOfSight(grid, path[anchor], path[i + 1])) continue;
    out.push_back(path[i]);
    anchor = i;
  }
  return out;
}

}  // namespace

bool lineOfSight(const OccupancyGrid& grid, const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  return traverse(a, b, [&](const Eigen::Vector3i& c) { return !grid.isBlocked(c); });
}

bool lineOfSight(const BrickGrid& grid, const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
  return traverse(a, b, [&](const Eigen::Vector3i& c) { return !grid.isBlocked(c); });
}

std::vector<Eigen::Vector3i> shortcutPath(const OccupancyGrid& grid,
                                          const std::vector<Eigen::Vector3i>& path) {
  return shortcut(grid, path);
}

std::vector<Eigen::Vector3i> shortcutPath(const BrickGrid& grid,
                                          const std::vector<Eigen::Vector3i>& path) {
  return shortcut(grid, path);
}

double pathLength_m(const GridGeometry& geometry, const std::vector<Eigen::Vector3i>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    length += (path[i] - path[i - 1]).cast<double>().norm();
  }
  return length * geometry.resolution_m();
}

std::vector<Eigen::Vector3d> cellCenters_W(const GridGeometry& geometry,
                                           const std::vector<Eigen::Vector3i>& path) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(path.size());
  for (const Eigen::Vector3i& c : path) points.push_back(geometry.cellCenter_W(c));
  return points;
}

}  // namespace uavsim::planning
