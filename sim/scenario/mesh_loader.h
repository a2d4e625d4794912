#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "sim/model/triangle_mesh.h"
#include "sim/scenario/input_limits.h"

namespace uavsim::sim {

// A mesh file that cannot be used: missing, unreadable, not a mesh, or without a single
// triangle. what() names the file and the problem; the world loader puts it behind the
// location of the `mesh:` key.
class MeshLoadError : public std::runtime_error {
 public:
  MeshLoadError(const std::string& file, const std::string& problem);

  const std::string& file() const { return file_; }
  // What is wrong with it: what() without the file's name.
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  std::string problem_;
};

// The deepest nesting readMeshFile accepts, checked before assimp reads the file: its
// importers recurse once per level, and a file nested tens of thousands of levels deep
// overflowed the stack. It bounds, whatever the file's name:
//  - XML elements (any file, as an XML importer reads it), and Collada's node hierarchy:
//    nested <node> elements plus the nodes each <instance_node> brings in;
//  - JSON arrays and objects (a file that starts like JSON, a glb's JSON chunk), and the
//    glTF node hierarchy through `children`.
// Real meshes nest a few dozen levels. A node that is its own descendant is refused too.
// Zipped (zae, 3mf) and other formats are not scanned; readMeshFile reads them in a child
// process.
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
//
// A file whose extension is not one of the contract's formats (dae, obj, stl, ply, gltf, glb)
// goes to one of assimp's other importers, which nothing here scans or fuzzes: assimp reads
// it in a child process (runInChildProcess), which hands back the triangles. A crash there
// (a stack overflow, a bug in the importer) is then a MeshLoadError saying so, not the end
// of the caller; an import that runs longer than kMeshImportTimeout (plus a second per MB) is
// stopped, and its memory is bounded (meshImportMemoryIsBounded). The contract's formats are
// read in the caller's process (a child costs a fork and a cold heap, about 9 ms a file).
TriangleMesh readMeshFile(const std::string& path, const LoadOptions& options = {});

// readMeshFile in the caller's process: what the fuzzing harness calls, so that a crash is its
// own, and readMeshFile's fall-back when no child process can be made.
TriangleMesh readMeshFileInProcess(const std::string& path, const LoadOptions& options = {});

inline constexpr std::chrono::seconds kMeshImportTimeout{60};

// Whether readMeshFile's child may add at most max(4 GiB, 16 x the file's size) to its memory
// (a file that claims billions of elements fails there). Not under a sanitizer, which reserves
// terabytes of address space: the limit would stop it, not assimp.
bool meshImportMemoryIsBounded();

// readMeshFile through a process-wide cache keyed by the canonical path: each distinct
// file is read once per process however many callers or threads ask for it, and every
// caller gets the same immutable mesh. Safe to call from several threads. A failed read
// is not cached (each caller gets the error).
// A mesh read with options.allow_large is cached apart from one read within the limits.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path,
                                             const LoadOptions& options = {});

// How many times the cache has read a file so far, for tests of the once-per-file rule.
std::size_t meshFileReadCount();

}  // namespace uavsim::sim
