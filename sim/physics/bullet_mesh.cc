#include "sim/physics/bullet_mesh.h"

#include <btBulletCollisionCommon.h>

#include <stdexcept>

namespace uavsim::sim {

struct BulletMesh::Impl {
  // Storage first: the vertex array refers to it, the shape to the vertex array.
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> mesh;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

BulletMesh::BulletMesh(const std::vector<Eigen::Vector3d>& vertices_O,
                       const std::vector<Eigen::Vector3i>& triangles, const std::string& owner)
    : impl_(std::make_unique<Impl>()) {
  if (vertices_O.empty() || triangles.empty()) {
    throw std::invalid_argument(owner + " has no triangles");
  }
  const int num_vertices = static_cast<int>(vertices_O.size());
  for (const Eigen::Vector3d& v : vertices_O) {
    if (!v.allFinite()) throw std::invalid_argument(owner + " has a non-finite vertex");
  }
  for (const Eigen::Vector3i& t : triangles) {
    if ((t.array() < 0).any() || (t.array() >= num_vertices).any()) {
      throw std::invalid_argument(owner + " has a triangle index outside [0, " +
                                  std::to_string(num_vertices) + ")");
    }
  }
  Impl& m = *impl_;
  m.vertices.reserve(3 * vertices_O.size());
  for (const Eigen::Vector3d& v : vertices_O)
    m.vertices.insert(m.vertices.end(), {v.x(), v.y(), v.z()});
  m.indices.reserve(3 * triangles.size());
  for (const Eigen::Vector3i& t : triangles)
    m.indices.insert(m.indices.end(), {t.x(), t.y(), t.z()});
  m.mesh = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(triangles.size()), m.indices.data(), 3 * static_cast<int>(sizeof(int)),
      num_vertices, m.vertices.data(), 3 * static_cast<int>(sizeof(btScalar)));
  m.shape = std::make_unique<btBvhTriangleMeshShape>(m.mesh.get(), true);
}

BulletMesh::~BulletMesh() = default;

btBvhTriangleMeshShape* BulletMesh::shape() const { return impl_->shape.get(); }

int BulletMesh::triangleCount() const { return static_cast<int>(impl_->indices.size() / 3); }

}  // namespace uavsim::sim
