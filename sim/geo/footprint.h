#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/model/triangle_mesh.h"

namespace uavsim::sim::geo {

// A polygon in the local frame (metres): its outer ring and holes, each a list of points with the
// first not repeated at the end.
struct Footprint {
  std::vector<Eigen::Vector2d> outer;
  std::vector<std::vector<Eigen::Vector2d>> holes;
};

// Why a footprint is not a valid polygon (GEOS's reason and place: "Self-intersection at
// (x, y)"), or empty when it is valid. Valid as OGC simple features: rings closed and simple,
// holes inside the outer ring and apart from each other.
std::string footprintProblem(const std::vector<Footprint>& polygons);

// The area of the polygons (holes taken out), square metres.
double footprintArea_m2(const std::vector<Footprint>& polygons);

// The polygons extruded from z = base_m to z = top_m: a closed solid, its faces wound
// counter-clockwise seen from outside. The caps are GEOS's constrained Delaunay triangulation
// of each polygon, so holes stay open and concave outlines exact. `polygons` must be valid
// (footprintProblem empty).
TriangleMesh extrudeFootprint(const std::vector<Footprint>& polygons, double base_m, double top_m);

// Whether p lies inside the polygons (not in a hole).
bool footprintContains(const std::vector<Footprint>& polygons, const Eigen::Vector2d& p);

}  // namespace uavsim::sim::geo
