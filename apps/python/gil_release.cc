#include "apps/python/gil_release.h"

#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <thread>

namespace uavsim::python {
namespace {

std::mutex g_mutex;
std::condition_variable g_changed;
bool g_exiting = false;         // guarded by g_mutex
std::thread::id g_exit_thread;  // the thread finalizing the interpreter; g_mutex
int g_working = 0;  // threads in C++ with the GIL released (a GilRelease's scope); g_mutex
int g_taking = 0;   // threads between deciding to take the GIL and holding it; g_mutex

// Once the interpreter exits, every thread but the finalizing one stops where it comes back from
// C++ (or would enter it), holding nothing, for the process to end.
bool parkedAtExit() { return g_exiting && std::this_thread::get_id() != g_exit_thread; }

[[noreturn]] void waitForTheProcessToEnd(std::unique_lock<std::mutex>& lock) {
  g_changed.notify_all();
  lock.unlock();
  for (;;) ::pause();
}

}  // namespace

GilRelease::GilRelease() : state_(PyEval_SaveThread()) { enter(); }

GilRelease::~GilRelease() { take(); }

void GilRelease::enter() {
  std::unique_lock<std::mutex> lock(g_mutex);
  if (parkedAtExit()) waitForTheProcessToEnd(lock);
  ++g_working;
}

void GilRelease::take() {
  {
    std::unique_lock<std::mutex> lock(g_mutex);
    --g_working;
    if (parkedAtExit()) waitForTheProcessToEnd(lock);
    ++g_taking;
  }
  PyEval_RestoreThread(state_);
  std::lock_guard<std::mutex> lock(g_mutex);
  --g_taking;
  g_changed.notify_all();
}

bool GilRelease::signalsOk() {
  {
    // At exit the work stops: the caller unwinds to the destructor, which parks.
    std::lock_guard<std::mutex> lock(g_mutex);
    if (parkedAtExit()) return false;
  }
  take();
  const bool ok = PyErr_CheckSignals() == 0;
  state_ = PyEval_SaveThread();
  enter();
  return ok;
}

void onInterpreterExit() {
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_exiting = true;
    g_exit_thread = std::this_thread::get_id();  // atexit runs on the thread that finalizes
  }
  // Finalizing frees the module's objects: first every thread working in C++ on one comes back
  // and parks (a flight's poll stops it within milliseconds), and the threads already taking
  // the GIL get it and run on in Python (their next call into C++ parks).
  PyThreadState* state = PyEval_SaveThread();
  {
    std::unique_lock<std::mutex> lock(g_mutex);
    g_changed.wait(lock, [] { return g_taking == 0 && g_working == 0; });
  }
  PyEval_RestoreThread(state);
}

}  // namespace uavsim::python
