#include "apps/python/thread_pool.h"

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

}  // namespace

ThreadPool::ThreadPool(int threads) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

std::size_t ThreadPool::drain(Job& job) {
  std::size_t ran = 0;
  for (std::size_t i = job.next.fetch_add(1); i < job.n; i = job.next.fetch_add(1)) {
    try {
      (*job.job)(i);
    } catch (...) {
      job.errors[i] = std::current_exception();
    }
    ++ran;
    if (job.left.fetch_sub(1) == 1) job.left.notify_all();
  }
  return ran;
}

void ThreadPool::work() {
  std::uint64_t seen = 0;
  while (true) {
    spinUntil([&] { return stop_.load() || generation_.load() != seen; });
    std::shared_ptr<Job> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      ++sleepers_;
      wake_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
      --sleepers_;
      if (stop_) return;
      seen = generation_.load();
      job = current_;
    }
    helped_.fetch_add(drain(*job));
  }
}

double ThreadPool::helpedShare() const {
  return indices_ == 0 ? 0.0 : static_cast<double>(helped_.load()) / static_cast<double>(indices_);
}

void ThreadPool::run(std::size_t n, const std::function<void(std::size_t)>& job) {
  if (n == 0) return;
  const auto work = std::make_shared<Job>();
  work->job = &job;
  work->n = n;
  work->left = n;
  work->errors.assign(n, nullptr);
  indices_ += n;
  bool shared = !workers_.empty() && n > 1;
  if (shared && alone_left_ > 0) {
    --alone_left_;
    shared = false;
  } else if (shared) {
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
  if (shared) {
    bool asleep = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      current_ = work;
      generation_.fetch_add(1);
      asleep = sleepers_ > 0;
    }
    if (asleep) wake_.notify_all();  // the spinning ones see the generation change
  }
  drain(*work);
  if (!spinUntil([&] { return work->left.load() == 0; })) {
    for (std::size_t left = work->left.load(); left != 0; left = work->left.load()) {
      work->left.wait(left);
    }
  }
  for (const std::exception_ptr& e : work->errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace uavsim::python
