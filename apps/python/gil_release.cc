#include "apps/python/gil_release.h"

#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace uavsim::python {
namespace {

// A step releases and takes the GIL back every control period (a microsecond or two of C++):
// so the common path is two atomic counts, and the mutex is taken only once the interpreter
// exits. Sequentially consistent: a thread counts itself in, then reads g_exiting; the exiting
// thread sets g_exiting, then reads the count. One of the two sees the other.
std::atomic<bool> g_exiting{false};
std::atomic<int> g_active{0};   // threads in C++ with the GIL released or taking it back
std::thread::id g_exit_thread;  // the thread finalizing the interpreter; set before g_exiting
std::mutex g_mutex;             // for g_changed, at exit
std::condition_variable g_changed;

// Once the interpreter exits, every thread but the finalizing one stops where it comes back from
// C++ (or would enter it), holding nothing, for the process to end.
bool parkedAtExit() { return g_exiting.load() && std::this_thread::get_id() != g_exit_thread; }

void leave() {
  if (g_active.fetch_sub(1) == 1 && g_exiting.load()) {
    std::lock_guard<std::mutex> lock(g_mutex);  // the exiting thread waits for the count
    g_changed.notify_all();
  }
}

[[noreturn]] void waitForTheProcessToEnd() {
  leave();
  for (;;) ::pause();
}

}  // namespace

GilRelease::GilRelease() : state_(PyEval_SaveThread()) { enter(); }

GilRelease::~GilRelease() { take(); }

void GilRelease::enter() {
  g_active.fetch_add(1);
  if (parkedAtExit()) waitForTheProcessToEnd();
}

void GilRelease::take() {
  // Still counted: the exiting thread waits until this thread holds the GIL (then runs on in
  // Python; its next call into C++ parks).
  if (parkedAtExit()) waitForTheProcessToEnd();
  PyEval_RestoreThread(state_);
  leave();
}

bool GilRelease::signalsOk() {
  // At exit the work stops: the caller unwinds to the destructor, which parks.
  if (parkedAtExit()) return false;
  take();
  const bool ok = PyErr_CheckSignals() == 0;
  state_ = PyEval_SaveThread();
  enter();
  return ok;
}

void onInterpreterExit() {
  g_exit_thread = std::this_thread::get_id();  // atexit runs on the thread that finalizes
  g_exiting.store(true);
  // Finalizing frees the module's objects: first every thread working in C++ on one comes back
  // and parks (a flight's poll stops it within milliseconds), and the threads already taking
  // the GIL get it and run on in Python (their next call into C++ parks).
  PyThreadState* state = PyEval_SaveThread();
  {
    std::unique_lock<std::mutex> lock(g_mutex);
    g_changed.wait(lock, [] { return g_active.load() == 0; });
  }
  PyEval_RestoreThread(state);
}

}  // namespace uavsim::python
