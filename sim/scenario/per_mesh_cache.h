#pragma once

#include <iterator>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "sim/model/triangle_mesh.h"

namespace uavsim::sim {

// One value per distinct mesh alive in the process (a BVH, a collision shape: a pure function
// of the mesh), built on first use and dropped once the mesh is gone. One scenario's mesh is
// used by the mission checks, the planner, the flight's physics, clearance and range sensing,
// and a batch's runs share their world's meshes: each builds what it needs once. Thread-safe.
template <typename Value>
class PerMeshCache {
 public:
  // build(const TriangleMesh&) -> std::shared_ptr<const Value>, called under the cache's lock
  // when `mesh` has no value yet.
  template <typename Build>
  std::shared_ptr<const Value> get(const std::shared_ptr<const TriangleMesh>& mesh,
                                   const Build& build) {
    std::lock_guard lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end();) {
      it = it->second.mesh.expired() ? entries_.erase(it) : std::next(it);
    }
    const auto it = entries_.find(mesh.get());
    // The same object, not another at a reused address: the same owner and still alive.
    if (it != entries_.end() && !it->second.mesh.owner_before(mesh) &&
        !mesh.owner_before(it->second.mesh)) {
      return it->second.value;
    }
    std::shared_ptr<const Value> value = build(*mesh);
    entries_[mesh.get()] = {mesh, value};
    return value;
  }

 private:
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    std::shared_ptr<const Value> value;
  };
  std::mutex mutex_;
  std::unordered_map<const TriangleMesh*, Entry> entries_;
};

}  // namespace uavsim::sim
