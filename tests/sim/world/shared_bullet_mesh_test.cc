#include "sim/world/shared_bullet_mesh.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

namespace uavsim::sim {
namespace {

std::shared_ptr<const TriangleMesh> tetrahedron(double size_m) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices_m = {{0, 0, 0}, {size_m, 0, 0}, {0, size_m, 0}, {0, 0, size_m}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

TEST(SharedBulletMesh, OnePerDistinctMeshForAsLongAsTheMeshLives) {
  const auto a = tetrahedron(1.0);
  const auto b = tetrahedron(1.0);  // equal, but another mesh
  const std::shared_ptr<const BulletMesh> first = sharedBulletMesh(a, "object 'a'");
  EXPECT_EQ(sharedBulletMesh(a, "object 'a2'").get(), first.get());
  EXPECT_NE(sharedBulletMesh(b, "object 'b'").get(), first.get());
  EXPECT_EQ(first->triangleCount(), 4);

  // Once its mesh is gone the entry goes too: a later mesh, perhaps at the same address, gets
  // its own, while a holder of the old one keeps it.
  std::shared_ptr<const BulletMesh> kept = sharedBulletMesh(tetrahedron(2.0), "object 'c'");
  auto d = std::make_shared<TriangleMesh>(*tetrahedron(3.0));
  d->triangles.pop_back();
  const std::shared_ptr<const BulletMesh> fresh = sharedBulletMesh(d, "object 'd'");
  EXPECT_EQ(fresh->triangleCount(), 3);
  EXPECT_EQ(kept->triangleCount(), 4);
}

TEST(SharedBulletMesh, AMissingOrUnusableMeshNamesItsObject) {
  EXPECT_THROW(sharedBulletMesh(nullptr, "object 'x'"), std::invalid_argument);
  auto empty = std::make_shared<TriangleMesh>();
  try {
    sharedBulletMesh(empty, "object 'shed'");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "object 'shed' has no triangles");
  }
}

}  // namespace
}  // namespace uavsim::sim
