#pragma once

#include <string>

namespace uavsim::sim {

// Bounds a mesh file's nesting at kMaxMeshNestingDepth (mesh_loader.h) before assimp reads it:
// XML elements (any file, as an XML importer reads it) and Collada's node hierarchy, JSON
// (a file that starts like it, a glb's JSON chunk) and the glTF node hierarchy, whatever the
// file's name, since assimp picks an importer by content too. Throws MeshLoadError.
void checkMeshNesting(const std::string& path);

}  // namespace uavsim::sim
