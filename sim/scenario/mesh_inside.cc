#include "sim/scenario/mesh_inside.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace uavsim::sim {
namespace {

std::uint64_t edgeKey(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) |
         static_cast<std::uint32_t>(to);
}

// Möller-Trumbore: whether the ray o + t d, t > 0, crosses triangle (a, b, c).
bool rayCrosses(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-300) return false;  // parallel to the face
  const double inv = 1.0 / det;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) * inv;
  if (u < 0.0 || u > 1.0) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0.0 || u + v > 1.0) return false;
  return e2.dot(q) * inv > 0.0;
}

}  // namespace

bool isClosedMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.triangles.size() * 3);
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[edgeKey(t[k], t[(k + 1) % 3])] > 1) return false;  // not consistent
    }
  }
  for (const auto& [key, count] : directed) {
    const int from = static_cast<int>(key >> 32), to = static_cast<int>(key & 0xffffffffu);
    if (directed.find(edgeKey(to, from)) == directed.end()) return false;  // a border edge
  }
  return true;
}

bool closedMeshContains(const TriangleMesh& mesh, const Eigen::Vector3d& p_M) {
  if (!mesh.bounds().contains(p_M)) return false;
  // Irrational components: no face of a modelled (axis-aligned, grid) mesh is parallel
  // to it, and it passes through an edge or a vertex only by a coincidence of measure 0.
  const Eigen::Vector3d d =
      Eigen::Vector3d(std::sqrt(2.0) - 1.0, std::acos(-1.0) - 3.0, std::sqrt(3.0) - 1.0)
          .normalized();
  int crossings = 0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    crossings +=
        rayCrosses(p_M, d, mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]]);
  }
  return crossings % 2 == 1;
}

bool insideSolid(const WorldObject& object, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_O = object.X_WO.inverse() * p_W;
  if (const auto* mesh = std::get_if<MeshShape>(&object.shape)) {
    return mesh->mesh && isClosedMesh(*mesh->mesh) && closedMeshContains(*mesh->mesh, p_O);
  }
  if (const auto* voxels = std::get_if<VoxelShape>(&object.shape)) {
    const Eigen::Vector3d c = (p_O - voxels->origin_m) / voxels->resolution_m;
    const Eigen::Vector3i cell(static_cast<int>(std::floor(c.x())),
                               static_cast<int>(std::floor(c.y())),
                               static_cast<int>(std::floor(c.z())));
    for (const Eigen::Vector3i& occupied : voxels->cells) {
      if (occupied == cell) return true;
    }
  }
  return false;
}

}  // namespace uavsim::sim
