// libFuzzer: the mesh reader (assimp behind the project's checks). The first byte picks
// the format by extension, the rest is the file: OBJ, STL or PLY.
#include <exception>

#include "sim/scenario/mesh_loader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* kNames[] = {"mesh.obj", "mesh.stl", "mesh.ply"};
  const std::string path = uavsim::fuzz::writeInput(kNames[data[0] % 3], data + 1, size - 1);
  try {
    (void)uavsim::sim::readMeshFileInProcess(path);  // a crash must be this process's
  } catch (const uavsim::sim::MeshLoadError&) {
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
