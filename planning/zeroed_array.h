#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace uavsim::planning {

// An array that comes from the allocator already zeroed (calloc): a large one is untouched zero
// pages, so only the pages later written cost time and memory. Per-cell memory of the planners
// (an occupancy grid's bytes, A*'s nodes), whose cost must follow what a mission touches, not the
// grid's volume.
struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};
template <typename T>
using ZeroedArray = std::unique_ptr<T[], FreeDeleter>;

// Throws std::bad_alloc when the allocator refuses.
template <typename T>
ZeroedArray<T> zeroedArray(std::size_t n) {
  static_assert(std::is_trivially_copyable_v<T>, "zero bytes must be a valid T");
  void* p = std::calloc(std::max<std::size_t>(n, 1), sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return ZeroedArray<T>(static_cast<T*>(p));
}

}  // namespace uavsim::planning
