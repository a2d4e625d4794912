#pragma once

#include <Eigen/Core>

#include "sim/model/triangle_mesh.h"
#include "sim/model/world.h"

namespace uavsim::sim {

// Whether the mesh is closed (watertight and consistently oriented): every directed edge
// appears in exactly one triangle and its reverse in exactly one other. Only a closed
// mesh has an inside (docs/clearance.md).
bool isClosedMesh(const TriangleMesh& mesh);

// Whether p_M (mesh frame) is inside a closed mesh: the parity of the crossings of a ray
// in a fixed direction that no axis-aligned or rational face lines up with. Meaningless
// for a mesh that is not closed (isClosedMesh).
bool closedMeshContains(const TriangleMesh& mesh, const Eigen::Vector3d& p_M);

// Whether p_W is inside the solid of a world object: inside its closed mesh or in one of
// its occupied voxel cells. False for primitives (their distance says it) and for meshes
// that are not closed.
bool insideSolid(const WorldObject& object, const Eigen::Vector3d& p_W);

}  // namespace uavsim::sim
