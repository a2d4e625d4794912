#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

namespace uavsim::python {

// A fixed set of threads that run one job over the indices 0..n-1 per call and return when
// all are done: the vector environment's step, a control period of every flight at once.
// The calling thread takes indices too, so a call (but one placed on the owners) never waits
// for a thread that has not started: on a machine whose cores are busy with other programs it
// does the work alone rather than stall. A step's work is microseconds and the next call
// follows within microseconds, less than waking a sleeping thread takes: so a thread out of
// work spins for up to kSpin before it sleeps (bounded: the machine may be shared). When the others
// ran under kMinHelp of a window's indices (their cores busy elsewhere: their spinning only took
// time from the caller), the caller runs the next kAloneCalls calls alone, the others asleep,
// then tries them again. A call allocates nothing and takes no lock while the threads spin.
class ThreadPool {
 public:
  static constexpr std::chrono::microseconds kSpin{50};
  static constexpr std::uint64_t kWindow = 256;  // calls a share of help is measured over
  static constexpr double kMinHelp = 0.15;
  static constexpr std::uint64_t kAloneCalls = 16 * kWindow;
  static constexpr std::size_t kMaxIndices = 0xffff;

  // `threads` in all, the caller's included (at least 1).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // job(i) for every i in [0, n) (n <= kMaxIndices), each once, on any of the threads. After
  // every index has run, rethrows the exception of the lowest index that threw. One call at
  // a time. start() hands the job to the spinning threads and returns at once (the caller may
  // do other work meanwhile: `job` must outlive finish()); finish() wakes the sleeping ones,
  // runs what is left on the calling thread and waits for the rest. run() is both.
  // kOwners: every index on the thread whose chunk holds it, the sleeping threads woken and
  // waited for: what a job allocates then lies in that thread's heap, away from the cache
  // lines of the others' flights (for the resets that build the flights a step then runs on
  // the same threads).
  enum class Placement { kAny, kOwners };
  template <typename Job>
  void start(std::size_t n, Job& job, Placement placement = Placement::kAny) {
    startRaw(
        n, [](void* j, std::size_t i) { (*static_cast<Job*>(j))(i); },
        const_cast<void*>(static_cast<const void*>(&job)), placement);
  }
  void finish();
  template <typename Job>
  void run(std::size_t n, Job&& job, Placement placement = Placement::kAny) {
    start(n, job, placement);
    finish();
  }
  // The share of the indices run so far that the other threads ran (0 with none).
  double helpedShare() const;

 private:
  using Function = void (*)(void*, std::size_t);
  void startRaw(std::size_t n, Function function, void* context, Placement placement);
  void work(std::size_t thread);
  // Claims and runs the indices of the job of generation `tag` while any are left: those of
  // the thread's own chunk first, then the others'.
  std::size_t drain(std::uint32_t tag, std::size_t thread);

  // Each thread has a chunk of a job's indices (the caller the first): the same flights
  // every step, whose state stays in that core's cache (taken by whichever thread came first,
  // a flight's state moved between the cores at every step). A thread out of work takes from
  // the others' chunks. A chunk's claim packs the job's generation (bits 32..63), the chunk's
  // end (16..31) and its next index (0..15): a thread claims an index with one
  // compare-and-swap that also checks the job is still the one it woke for, so a thread late
  // for a job never touches the next. claim_ holds the generation the threads wait on.
  static constexpr std::uint64_t kIndexMask = 0xffff;
  struct alignas(64) Chunk {
    std::atomic<std::uint64_t> claim{0};
  };
  // What a spinning thread reads on one line (stop_ too), written only when a job starts.
  std::unique_ptr<Chunk[]> chunks_;
  alignas(64) std::atomic<std::uint64_t> claim_{0};
  std::atomic<bool> stop_{false};
  Function function_ = nullptr;  // the job's, written before claim_ publishes it
  void* context_ = nullptr;
  bool owners_only_ = false;                // Placement::kOwners: a thread runs its own chunk only
  std::vector<std::exception_ptr> errors_;  // per index, of the job running
  alignas(64) std::atomic<std::size_t> left_{0};  // indices not finished; the caller waits
  std::atomic<int> sleepers_{0};                  // workers waiting on claim_ (none: no wake-up)
  // Apart from left_: a worker adding to it as the caller's wait ends would take that line
  // from the caller once more.
  alignas(64) std::atomic<std::uint64_t> helped_{0};  // indices the workers ran
  // Below: the caller's alone, on lines the threads do not read (its writes each step would
  // take them from the spinning threads).
  alignas(64) std::vector<std::thread> workers_;
  std::uint32_t tag_ = 0;           // the generation of the last job handed to the other threads
  std::size_t n_ = 0;               // the last job's indices
  bool shared_ = false;             // the last job was handed to the other threads
  std::uint64_t indices_ = 0;       // run so far, by every thread
  std::uint64_t window_calls_ = 0;  // calls of the window being measured, with the others
  std::uint64_t window_indices_ = 0;
  std::uint64_t window_helped_start_ = 0;
  std::uint64_t alone_left_ = 0;  // calls still to run alone
};

}  // namespace uavsim::python
