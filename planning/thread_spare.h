#pragma once

#include <cstdint>

namespace uavsim::planning {

// One T per thread, kept for the thread's next user: memory a destroyed planner leaves so that the
// next one (a batch's next flight) needs neither the allocator's clearing nor fresh pages.
// get() may be called from any destructor, even one that runs while the thread's storage is being
// destroyed: it then returns null, and the caller frees what it would have left.
template <typename T>
class ThreadSpare {
 public:
  static T* get() {
    if (state() == State::kGone) return nullptr;
    thread_local Holder holder;
    state() = State::kAlive;
    return &holder.value;
  }

 private:
  enum class State : std::uint8_t { kUnused, kAlive, kGone };
  // Trivially destructible, so readable until the thread ends.
  static State& state() {
    thread_local State s = State::kUnused;
    return s;
  }
  struct Holder {
    T value;
    ~Holder() { state() = State::kGone; }
  };
};

}  // namespace uavsim::planning
