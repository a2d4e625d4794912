#pragma once

namespace uavsim::sim {

// What one ray hit: the range along it to the first surface and the tag of the shape hit.
struct RayHit {
  double range_m = 0.0;  // +inf when nothing is hit within the ray's length
  int tag = -1;          // the `tag` the shape was added with; -1 when nothing is hit
};

}  // namespace uavsim::sim
