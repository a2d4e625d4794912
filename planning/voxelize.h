#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planning/grid_geometry.h"
#include "planning/grid_window.h"
#include "planning/occupancy_grid.h"

namespace uavsim::planning {

// Voxelisation of world geometry into an OccupancyGrid: pure geometry, Eigen only; sim/ calls
// these for the objects of a world. Each voxelize* function marks as occupied every grid cell
// the shape meets, visiting only the cells of the shape's bounding box (clipped to the grid),
// and returns how many cells it turned from free to occupied. Geometry outside the grid is
// ignored. The tests are exact (no centre-point sampling, so a 1.5 cm conductor blocks every
// 1 m cell it passes through), with one convention for what "meets" means:
//  - Solids (sphere, capsule, box, cylinder, foreign voxels) occupy a cell when they overlap
//    its interior: a box whose face lies on a cell boundary does not spill into the next cell.
//  - Triangles are surfaces of zero volume and occupy a cell when they meet the closed cell,
//    so a face lying exactly on a cell boundary occupies the cells on both sides. Only the
//    surface of a mesh is voxelised; its inside stays free.
// Every predicate below is exact up to floating-point rounding, except that axes of a
// separating-axis test whose cross product is shorter than 1e-6 (edges parallel within
// 1e-6 rad) are skipped, which can only add cells (conservative).

// Akenine-Moller separating-axis test of a triangle against a closed axis-aligned box
// (13 axes: 3 box normals, the triangle normal, 9 edge cross products). Degenerate triangles
// (segments, points) are handled exactly.
bool triangleMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::AlignedBox3d& box);
// Squared distance from a point to a closed axis-aligned box (0 inside).
double squaredDistance(const Eigen::Vector3d& p, const Eigen::AlignedBox3d& box);
// Exact squared distance from the segment [a, b] to a closed axis-aligned box: the squared
// distance along the segment is convex and piecewise quadratic between the parameters where
// the segment crosses the box's slab planes, so its minimum is the vertex of one piece.
double squaredDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::AlignedBox3d& box);
// Interior overlap of an oriented box (pose X_WB, centre at the origin of B, full edge lengths
// size_m along B's axes) and an axis-aligned box: 15-axis separating-axis test.
bool orientedBoxOverlapsBox(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& size_m,
                            const Eigen::AlignedBox3d& box);
// Interior overlap of a solid cylinder (pose X_WC, axis z_C, centred at the origin of C) and an
// axis-aligned box. Exact: the box clipped to the cylinder's slab |z_C| <= height/2 is a convex
// polytope, whose projection onto the x_C-y_C plane (the hull of its projected vertices) must
// come closer than the radius to the axis.
bool cylinderOverlapsBox(const Eigen::Isometry3d& X_WC, double radius_m, double height_m,
                         const Eigen::AlignedBox3d& box);

// The world boxes the voxelisers below visit the cells of (GridGeometry::cellRange): nothing
// outside them is marked.
Eigen::AlignedBox3d triangleBounds_W(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                     const Eigen::Vector3d& c_W);
Eigen::AlignedBox3d sphereBounds_W(const Eigen::Vector3d& center_W, double radius_m);
Eigen::AlignedBox3d capsuleBounds_W(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                                    double radius_m);
Eigen::AlignedBox3d boxBounds_W(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& size_m);
Eigen::AlignedBox3d cylinderBounds_W(const Eigen::Isometry3d& X_WC, double radius_m,
                                     double height_m);

// Throw std::invalid_argument for non-finite input and for sizes or radii that are not > 0.
int64_t voxelizeTriangle(OccupancyGrid& grid, const Eigen::Vector3d& a_W,
                         const Eigen::Vector3d& b_W, const Eigen::Vector3d& c_W);
// An indexed triangle mesh; every index must be a valid vertex.
int64_t voxelizeMesh(OccupancyGrid& grid, const std::vector<Eigen::Vector3d>& vertices_W,
                     const std::vector<Eigen::Vector3i>& triangles);
int64_t voxelizeSphere(OccupancyGrid& grid, const Eigen::Vector3d& center_W, double radius_m);
// A segment [a_W, b_W] swept by a ball: a power-line conductor piece, a pole, a cable.
int64_t voxelizeCapsule(OccupancyGrid& grid, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                        double radius_m);
int64_t voxelizeBox(OccupancyGrid& grid, const Eigen::Isometry3d& X_WB,
                    const Eigen::Vector3d& size_m);
int64_t voxelizeCylinder(OccupancyGrid& grid, const Eigen::Isometry3d& X_WC, double radius_m,
                         double height_m);
// Occupied cells of a voxel file laid out by `voxels` (its origin, resolution and size). When
// the voxel lattice coincides with the grid's (same resolution, origins a whole number of cells
// apart, both to 1e-9 cell) the cells map 1:1 by an integer offset; otherwise each voxel is
// voxelised as an axis-aligned solid box. Throws std::invalid_argument for a cell outside
// `voxels`.
int64_t markVoxelCells(OccupancyGrid& grid, const GridGeometry& voxels,
                       const std::vector<Eigen::Vector3i>& cells);

// The same into a window of a grid: exactly the cells of the window the functions above mark in
// the whole grid, the others untouched (only they are visited). Return what they marked there.
int64_t voxelizeTriangle(GridWindow& window, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                         const Eigen::Vector3d& c_W);
int64_t voxelizeMesh(GridWindow& window, const std::vector<Eigen::Vector3d>& vertices_W,
                     const std::vector<Eigen::Vector3i>& triangles);
int64_t voxelizeSphere(GridWindow& window, const Eigen::Vector3d& center_W, double radius_m);
int64_t voxelizeCapsule(GridWindow& window, const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W,
                        double radius_m);
int64_t voxelizeBox(GridWindow& window, const Eigen::Isometry3d& X_WB,
                    const Eigen::Vector3d& size_m);
int64_t voxelizeCylinder(GridWindow& window, const Eigen::Isometry3d& X_WC, double radius_m,
                         double height_m);
int64_t markVoxelCells(GridWindow& window, const GridGeometry& voxels,
                       const std::vector<Eigen::Vector3i>& cells);

}  // namespace uavsim::planning
