#pragma once

#include <vector>

#include <Eigen/Core>

#include "planning/brick_grid.h"
#include "planning/grid_geometry.h"
#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// Every cell that the closed segment between the centres of cells a and b touches, in order
// from a to b: a 3D supercover traversal (Amanatides-Woo with exact integer crossing times).
// Where the segment passes exactly through a cell edge or corner, every cell sharing that edge
// or corner is included, so the traversal is conservative there and agrees with the A* rule
// that a diagonal step needs the whole box it spans free.
std::vector<Eigen::Vector3i> supercover(const Eigen::Vector3i& a, const Eigen::Vector3i& b);

// True when every cell supercover(a, b) lists is inside the grid and free.
bool lineOfSight(const OccupancyGrid& grid, const Eigen::Vector3i& a, const Eigen::Vector3i& b);
bool lineOfSight(const BrickGrid& grid, const Eigen::Vector3i& a, const Eigen::Vector3i& b);

// Any-angle shortcutting of a grid path against `grid` (pass the inflated grid the path was
// planned on): greedily keeps, from each kept cell, the farthest following cell of the path
// still in line of sight, and drops the cells in between. Every new segment is checked with
// lineOfSight(); segments between cells that were consecutive in `path` are kept as given. The
// result starts and ends with the path's ends, and by the triangle inequality is never longer.
// A separate step so that the raw optimal path stays available.
std::vector<Eigen::Vector3i> shortcutPath(const OccupancyGrid& grid,
                                          const std::vector<Eigen::Vector3i>& path);
std::vector<Eigen::Vector3i> shortcutPath(const BrickGrid& grid,
                                          const std::vector<Eigen::Vector3i>& path);

// Length in metres of the polyline through the centres of `path`.
double pathLength_m(const GridGeometry& geometry, const std::vector<Eigen::Vector3i>& path);
// The centres of `path`'s cells in the world frame.
std::vector<Eigen::Vector3d> cellCenters_W(const GridGeometry& geometry,
                                           const std::vector<Eigen::Vector3i>& path);

}  // namespace uavsim::planning
