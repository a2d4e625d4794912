#include "sim/scenario/mesh_inside.h"

#include <gtest/gtest.h>

namespace uavsim::sim {
namespace {

// A unit cube, outward faces, as the loader joins its vertices.
TriangleMesh cube() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices_m.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

TEST(MeshInside, ACubeIsClosedAndHoldsItsCentre) {
  const TriangleMesh m = cube();
  EXPECT_TRUE(isClosedMesh(m));
  EXPECT_TRUE(closedMeshContains(m, {0.5, 0.5, 0.5}));
  EXPECT_TRUE(closedMeshContains(m, {0.01, 0.99, 0.5}));
  EXPECT_FALSE(closedMeshContains(m, {1.5, 0.5, 0.5}));
  EXPECT_FALSE(closedMeshContains(m, {-0.5, -0.5, -0.5}));
}

TEST(MeshInside, AMeshWithAHoleOrAFlippedFaceHasNoInside) {
  TriangleMesh open = cube();
  open.triangles.pop_back();
  EXPECT_FALSE(isClosedMesh(open));
  TriangleMesh flipped = cube();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(isClosedMesh(flipped));
}

TEST(MeshInside, AnObjectsPoseAndVoxelCellsCount) {
  WorldObject o;
  MeshShape shape;
  shape.mesh = std::make_shared<TriangleMesh>(cube());
  o.shape = shape;
  o.X_WO = Eigen::Isometry3d(Eigen::Translation3d(10, 0, 0));
  EXPECT_TRUE(insideSolid(o, {10.5, 0.5, 0.5}));
  EXPECT_FALSE(insideSolid(o, {0.5, 0.5, 0.5}));
  VoxelShape v;
  v.resolution_m = 2.0;
  v.size_cells = {4, 4, 4};
  v.cells = {{1, 1, 1}};
  o.shape = v;
  EXPECT_TRUE(insideSolid(o, {13, 3, 3}));
  EXPECT_FALSE(insideSolid(o, {11, 1, 1}));
}

}  // namespace
}  // namespace uavsim::sim
