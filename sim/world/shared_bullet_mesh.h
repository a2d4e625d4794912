#pragma once

#include <memory>
#include <string>

#include "sim/model/triangle_mesh.h"
#include "sim/physics/bullet_mesh.h"

namespace uavsim::sim {

// The Bullet form of a world's mesh (an object's mesh or a voxel object's surface), built once
// per distinct mesh and process and kept while the mesh lives (PerMeshCache): a flight's
// physics and range sensor, and every flight of a batch, share its BVH. `owner` names the
// object in an error (a mesh Bullet cannot use).
std::shared_ptr<const BulletMesh> sharedBulletMesh(const std::shared_ptr<const TriangleMesh>& mesh,
                                                   const std::string& owner);

}  // namespace uavsim::sim
