// libFuzzer: the world loader on arbitrary text (meshes through workDir()/meshes).
#include <exception>

#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavsim::fuzz::writeInput("world.yaml", data, size);
  try {
    (void)uavsim::sim::loadWorld(path);
  } catch (const uavsim::sim::LoadError&) {
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
