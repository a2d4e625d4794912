#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace uavsim::python {

// A fixed set of threads that run one job over the indices 0..n-1 per call and return when
// all are done: the vector environment's step, a control period of every flight at once.
// The calling thread takes indices too, so a call never waits for a thread that has not
// started: on a machine whose cores are busy with other programs it does the work alone
// rather than stall. A step's work is microseconds and the next call follows within
// microseconds, less than waking a sleeping thread takes: so a thread out of work spins for
// up to kSpin before it sleeps (bounded: the machine may be shared). When the others ran
// under kMinHelp of a window's indices (their cores busy elsewhere: their spinning only took
// time from the caller), the caller runs the next kAloneCalls calls alone, the others asleep,
// then tries them again.
class ThreadPool {
 public:
  static constexpr std::chrono::microseconds kSpin{50};
  static constexpr std::uint64_t kWindow = 256;  // calls a share of help is measured over
  static constexpr double kMinHelp = 0.15;
  static constexpr std::uint64_t kAloneCalls = 16 * kWindow;

  // `threads` in all, the caller's included (at least 1).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // job(i) for every i in [0, n), each once, on any of the threads. After every index has
  // run, rethrows the exception of the lowest index that threw. One call at a time.
  void run(std::size_t n, const std::function<void(std::size_t)>& job);
  // The share of the indices run so far that the other threads ran (0 with none).
  double helpedShare() const;

 private:
  // One call's work. A thread late for it finds no index left and never touches `job`.
  struct Job {
    const std::function<void(std::size_t)>* job = nullptr;
    std::size_t n = 0;
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> left{0};  // indices not finished; the caller waits on it
    std::vector<std::exception_ptr> errors;
  };

  void work();
  static std::size_t drain(Job& job);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;              // a new job (or stop), for the workers asleep
  std::atomic<std::uint64_t> generation_{0};  // counts jobs; written under mutex_
  std::atomic<bool> stop_{false};             // written under mutex_
  std::shared_ptr<Job> current_;              // guarded by mutex_
  int sleepers_ = 0;  // workers waiting on wake_ (none: no wake-up to pay for); guarded by mutex_
  std::uint64_t indices_ = 0;             // run so far, by every thread
  std::atomic<std::uint64_t> helped_{0};  // ... of them by the workers
  std::uint64_t window_calls_ = 0;        // calls of the window being measured, with the others
  std::uint64_t window_indices_ = 0;
  std::uint64_t window_helped_start_ = 0;
  std::uint64_t alone_left_ = 0;  // calls still to run alone
};

}  // namespace uavsim::python
