// libFuzzer: the scenario loader on arbitrary text (the world files it names are the
// project's own, through workDir()/worlds).
#include <exception>
#include <new>

#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = uavsim::fuzz::writeInput("scenario.yaml", data, size);
  try {
    (void)uavsim::sim::loadScenario(path);
  } catch (const uavsim::sim::LoadError&) {
  } catch (const std::bad_alloc&) {
    uavsim::fuzz::unexpected("std::bad_alloc");
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
