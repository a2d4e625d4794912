#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/scenario/triangle_mesh.h"

namespace uavsim::sim {

// A mesh file that cannot be used: missing, unreadable, not a mesh, or without a single
// triangle. what() names the file and the problem; the world loader puts it behind the
// location of the `mesh:` key.
class MeshLoadError : public std::runtime_error {
 public:
  MeshLoadError(const std::string& file, const std::string& problem);

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// The deepest nesting readMeshFile accepts, checked before assimp reads the file: its
// importers recurse once per level, and a file nested tens of thousands of levels deep
// overflowed the stack. It bounds, whatever the file's name:
//  - XML elements (any file, as an XML importer reads it), and Collada's node hierarchy:
//    nested <node> elements plus the nodes each <instance_node> brings in;
//  - JSON arrays and objects (a file that starts like JSON, a glb's JSON chunk), and the
//    glTF node hierarchy through `children`.
// Real meshes nest a few dozen levels. A node that is its own descendant is refused too.
// Zipped (zae, 3mf) and other formats are not scanned; assimp runs on a thread with a
// large stack for them.
inline constexpr std::size_t kMaxMeshNestingDepth = 1000;

// Reads every mesh of the file's scene with each node's transform applied, triangulated,
// identical vertices joined and degenerate triangles, lines and points dropped. The
// result is in metres with z up:
//  - Collada: the file's <unit> and <up_axis> (X_UP, Y_UP or Z_UP) are honoured;
//  - glTF 1 and 2: metres and +y up by the specification, rotated to +z up by
//    (x, y, z) -> (x, -z, y);
//  - every other format (OBJ, STL, PLY, ...) carries no unit or axis and is taken as it
//    is: metres, z up.
// Throws MeshLoadError, also for nesting beyond kMaxMeshNestingDepth. Reads the file every
// time; see loadMesh for the cached version.
TriangleMesh readMeshFile(const std::string& path);

// readMeshFile through a process-wide cache keyed by the canonical path: each distinct
// file is read once per process however many callers or threads ask for it, and every
// caller gets the same immutable mesh. Safe to call from several threads. A failed read
// is not cached (each caller gets the error).
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path);

// How many times the cache has read a file so far, for tests of the once-per-file rule.
std::size_t meshFileReadCount();

}  // namespace uavsim::sim
