#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace uavsim::sim {

// An indexed triangle set in metres, z up (after unit and axis conversion).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<Eigen::Vector3i> triangles;  // indices into vertices_m

  Eigen::AlignedBox3d bounds() const {
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : vertices_m) box.extend(v);
    return box;
  }
};

}  // namespace uavsim::sim
