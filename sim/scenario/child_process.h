#pragma once

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>

namespace uavsim::sim {

// Why a child process gave no answer.
class ChildProcessError : public std::runtime_error {
 public:
  enum class Kind {
    kThrew,    // work() threw: what() is its message
    kDied,     // killed by a signal, or exited before answering: what() says how
    kTimeout,  // still running at the deadline; it was killed
    kSystem,   // no pipe or no process could be made
  };
  ChildProcessError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Runs work() in a child process (fork) and returns the bytes it returned, so that whatever
// work() does to its process (a crash, a stack overflow, memory it corrupts) the caller's
// process is untouched. For code the project does not control reading files nobody checked:
// assimp's many importers. The child runs only work() and then ends (_exit: no atexit handlers,
// no stdio buffers flushed twice); it keeps the caller's standard streams, so a sanitizer's
// report still reaches stderr. work() must not take a lock another thread of the caller may
// hold (fork copies only the calling thread); the allocator's are safe (glibc takes them
// across fork). Throws ChildProcessError. Safe to call from several threads.
std::string runInChildProcess(const std::function<std::string()>& work,
                              std::chrono::milliseconds timeout);

}  // namespace uavsim::sim
