#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <vector>

#include "sim/model/world.h"

namespace uavsim::sim {

// What a world object looks like from above and how tall it is at each point, for the
// report's top and side views. Built from the object's triangles in the world frame
// (primitives are tessellated), rasterised onto a grid of square cells: each cell keeps
// the highest point of the object over it.
class ObjectFootprint {
 public:
  // `max_cells` bounds the raster's cells along its longer side.
  explicit ObjectFootprint(const WorldObject& object, int max_cells = 100);

  // Convex outline from above (world x-y, counter-clockwise) for boxes, spheres and
  // cylinders; empty for meshes and voxels, which are drawn as cells().
  const std::vector<Eigen::Vector2d>& outline_W() const { return outline_W_; }
  // The occupied cells whose top is at least `min_top_z_m` as rectangles (x0, y0, x1, y1),
  // runs along x merged. Successive thresholds draw contour bands (hills).
  std::vector<Eigen::Vector4d> cells(
      double min_top_z_m = -std::numeric_limits<double>::infinity()) const;
  // The object's highest point over the disc of `radius_m` around p_W (x-y), or none
  // when the object is not under that disc.
  std::optional<double> topNear(const Eigen::Vector2d& p_W, double radius_m) const;

  double cellSize() const { return cell_m_; }
  double topZ() const { return top_z_m_; }

 private:
  std::vector<Eigen::Vector2d> outline_W_;
  Eigen::Vector2d origin_W_ = Eigen::Vector2d::Zero();
  double cell_m_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<double> top_z_;  // NaN where empty; row-major, x fastest
  double top_z_m_ = 0.0;
};

// The object's surface as triangles in the world frame.
std::vector<Eigen::Matrix3d> objectTriangles_W(const WorldObject& object);

// Convex hull of points, counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

}  // namespace uavsim::sim
