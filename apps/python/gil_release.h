#pragma once

#include <Python.h>

#include <exception>

namespace uavsim::python {

// The GIL released for C++ work, in place of pybind11's gil_scoped_release, safe at interpreter
// exit: CPython ends a thread that takes the GIL back once the interpreter is finalizing (a
// daemon thread stepping an Env, say) with pthread_exit, whose unwinding through a noexcept
// destructor is std::terminate (SIGABRT), and finalizing frees objects such a thread may still
// be working on. So the module's exit handler (atexit, which runs before finalizing begins)
// waits for the threads working in C++ to come back, and from then on a thread coming back
// from C++, or entering it, never takes the GIL again: it waits for the process to end.
// Construct holding the GIL.
class GilRelease {
 public:
  GilRelease();
  ~GilRelease();
  GilRelease(const GilRelease&) = delete;
  GilRelease& operator=(const GilRelease&) = delete;

  // Takes the GIL for a moment to run Python's signal handlers (they run on the main thread
  // only; elsewhere this does nothing): false when one raised, KeyboardInterrupt for Ctrl-C, and
  // the Python error is then set (py::error_already_set picks it up once the GIL is back); false
  // too, without the GIL taken, once the interpreter exits (the work is to stop).
  bool signalsOk();

 private:
  void enter();
  void take();
  PyThreadState* state_;
};

// Thrown (with the GIL released) where a check of signalsOk() failed: the caller, the GIL back,
// throws py::error_already_set for the error Python set.
struct Interrupted : std::exception {
  const char* what() const noexcept override { return "interrupted by a signal"; }
};

// Marks the interpreter as exiting and waits for the threads taking the GIL back at that moment;
// registered with atexit at import. Call holding the GIL.
void onInterpreterExit();

}  // namespace uavsim::python
