#include "apps/python/thread_pool.h"

#include <algorithm>
#include <stdexcept>

namespace uavsim::python {
namespace {

// Spins until done() or ThreadPool::kSpin has passed; whether done() came true.
template <typename Done>
bool spinUntil(Done done) {
  const auto until = std::chrono::steady_clock::now() + ThreadPool::kSpin;
  while (!done()) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    if (std::chrono::steady_clock::now() > until) return false;
  }
  return true;
}

std::uint32_t tagOf(std::uint64_t claim) { return static_cast<std::uint32_t>(claim >> 32); }

}  // namespace

ThreadPool::ThreadPool(int threads)
    : chunks_(std::make_unique<Chunk[]>(static_cast<std::size_t>(std::max(threads, 1)))) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true);
  claim_.store(static_cast<std::uint64_t>(tag_ + 1) << 32);  // a new generation, no indices
  claim_.notify_all();
  for (std::thread& t : workers_) t.join();
}

std::size_t ThreadPool::drain(std::uint32_t tag, std::size_t thread) {
  std::size_t ran = 0;
  const std::size_t chunks = workers_.size() + 1;
  const std::size_t visited = owners_only_ ? 1 : chunks;
  for (std::size_t c = 0; c < visited; ++c) {
    std::atomic<std::uint64_t>& chunk = chunks_[(thread + c) % chunks].claim;
    std::uint64_t claim = chunk.load(std::memory_order_acquire);
    for (;;) {
      const std::uint64_t next = claim & kIndexMask;
      if (tagOf(claim) != tag || next >= ((claim >> 16) & kIndexMask)) break;
      if (!chunk.compare_exchange_weak(claim, claim + 1, std::memory_order_acq_rel)) continue;
      // The job cannot change before this index finishes: its fields are the tag's.
      try {
        function_(context_, next);
      } catch (...) {
        errors_[next] = std::current_exception();
      }
      ++ran;
      claim = chunk.load(std::memory_order_acquire);
    }
  }
  // Once, not per index: the caller waiting spins on left_, and each write took its line.
  if (ran > 0) {
    if (thread != 0) helped_.fetch_add(ran, std::memory_order_relaxed);
    if (left_.fetch_sub(ran) == ran) left_.notify_all();
  }
  return ran;
}

void ThreadPool::work(std::size_t thread) {
  std::uint32_t seen = 0;  // the tag at construction: a thread starting late still sees the
                           // first job, or the destructor's tag
  while (true) {
    const auto changed = [&] { return stop_.load() || tagOf(claim_.load()) != seen; };
    if (!spinUntil(changed)) {
      sleepers_.fetch_add(1);
      for (std::uint64_t c = claim_.load(); tagOf(c) == seen; c = claim_.load()) claim_.wait(c);
      sleepers_.fetch_sub(1);
    }
    if (stop_.load()) return;
    seen = tagOf(claim_.load());
    drain(seen, thread);
  }
}

double ThreadPool::helpedShare() const {
  return indices_ == 0 ? 0.0 : static_cast<double>(helped_.load()) / static_cast<double>(indices_);
}

void ThreadPool::startRaw(std::size_t n, Function function, void* context, Placement placement) {
  if (n > kMaxIndices) throw std::length_error("a thread pool job has at most 65535 indices");
  function_ = function;
  context_ = context;
  owners_only_ = placement == Placement::kOwners;
  errors_.assign(n, nullptr);  // keeps its storage: no allocation once at size
  left_.store(n, std::memory_order_relaxed);  // published with the chunks
  indices_ += n;
  shared_ = !workers_.empty() && n > 1;
  if (shared_ && owners_only_) {
    // not a step: not counted in the windows
  } else if (shared_ && alone_left_ > 0) {
    --alone_left_;
    shared_ = false;
  } else if (shared_) {
    if (window_calls_ == 0) window_helped_start_ = helped_.load();
    window_indices_ += n;
    if (++window_calls_ == kWindow) {
      const double help = static_cast<double>(helped_.load() - window_helped_start_) /
                          static_cast<double>(window_indices_);
      if (help < kMinHelp) alone_left_ = kAloneCalls;
      window_calls_ = 0;
      window_indices_ = 0;
    }
  }
  n_ = n;
  if (shared_) {
    ++tag_;
    const std::uint64_t tag = static_cast<std::uint64_t>(tag_) << 32;
    const std::size_t chunks = workers_.size() + 1;
    // Release stores, not sequentially consistent ones: each of those waited for its line to
    // come back from a spinning thread before the caller went on. A chunk's store publishes
    // function_, context_, errors_ and left_ to the thread that claims from it.
    for (std::size_t c = 0; c < chunks; ++c) {
      chunks_[c].claim.store(tag | (n * (c + 1) / chunks) << 16 | n * c / chunks,
                             std::memory_order_release);
    }
    claim_.store(tag, std::memory_order_release);
  }
}

void ThreadPool::finish() {
  if (shared_) {
    // The sleepers are woken here, after what the caller did meanwhile: the fence orders the
    // store of claim_ before the load of their count, as a worker counts itself asleep and
    // then looks at claim_ once more (one of the two sees the other); a sleeping thread takes
    // far longer to wake than the caller's work between start() and finish().
    std::atomic_thread_fence(std::memory_order_seq_cst);
    if (sleepers_.load() > 0) claim_.notify_all();
    drain(tag_, 0);
    if (!spinUntil([&] { return left_.load() == 0; })) {
      for (std::size_t left = left_.load(); left != 0; left = left_.load()) left_.wait(left);
    }
  } else {
    for (std::size_t i = 0; i < n_; ++i) {
      try {
        function_(context_, i);
      } catch (...) {
        errors_[i] = std::current_exception();
      }
    }
  }
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace uavsim::python
