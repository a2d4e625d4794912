// libFuzzer: the Moving AI map reader, behind the header check bench-planner makes before
// it (a map of more than 2^25 cells is refused there, before its grid is allocated).
#include <cstdio>
#include <exception>
#include <string>

#include "planning/movingai.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  double x = 0, y = 0, z = 0;
  if (std::sscanf(text.c_str(), " voxel %lf %lf %lf", &x, &y, &z) == 3 &&
      x * y * z > double(1 << 25)) {
    return 0;
  }
  try {
    (void)uavsim::planning::parseMovingAiMap(text, "map.3dmap");
  } catch (const uavsim::planning::MovingAiParseError&) {
  } catch (const std::exception& e) {
    uavsim::fuzz::unexpected(e.what());
  }
  return 0;
}
