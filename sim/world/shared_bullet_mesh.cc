#include "sim/world/shared_bullet_mesh.h"

#include <stdexcept>

#include "sim/scenario/per_mesh_cache.h"

namespace uavsim::sim {

std::shared_ptr<const BulletMesh> sharedBulletMesh(const std::shared_ptr<const TriangleMesh>& mesh,
                                                   const std::string& owner) {
  if (!mesh) throw std::invalid_argument(owner + ": the mesh was not loaded");
  static PerMeshCache<BulletMesh> cache;
  return cache.get(mesh, [&](const TriangleMesh& m) {
    return std::make_shared<const BulletMesh>(m.vertices_m, m.triangles, owner);
  });
}

}  // namespace uavsim::sim
