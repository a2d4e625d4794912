// libFuzzer: the voxel file reader.
#include <exception>

#include "sim/scenario/voxel_file.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavsim::fuzz::writeInput("field.vox", data, size);
  try {
    (void)uavsim::sim::readVoxelFile(path);
  } catch (const uavsim::sim::VoxelFileError&) {
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
