#include "sim/scenario/child_process.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <cerrno>
#include <cstring>
#include <exception>

namespace uavsim::sim {
namespace {

// The child's first byte: how the rest reads.
constexpr char kAnswer = 'A';  // work()'s bytes
constexpr char kThrew = 'T';   // the message of what work() threw

bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

[[noreturn]] void childMain(int fd, const std::function<std::string()>& work) {
  // Others' pipes stay open only in their own children: a caller waiting for the end of its
  // pipe would otherwise also wait for this child.
  if (fd > 3) ::close_range(3, static_cast<unsigned>(fd - 1), 0);
  ::close_range(static_cast<unsigned>(fd + 1), ~0u, 0);
  ::signal(SIGPIPE, SIG_DFL);
  char tag = kAnswer;
  std::string out;
  try {
    out = work();
  } catch (const std::exception& e) {
    tag = kThrew;
    out = e.what();
  } catch (...) {
    tag = kThrew;
    out = "an exception that is not a std::exception";
  }
  const bool sent = writeAll(fd, &tag, 1) && writeAll(fd, out.data(), out.size());
  ::_exit(sent ? 0 : 3);
}

std::string describeEnd(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::sigabbrev_np(sig);
    return std::string("was killed by signal ") + std::to_string(sig) + " (SIG" +
           (name != nullptr ? name : "?") + ", " + ::strsignal(sig) + ")";
  }
  if (WIFEXITED(status)) {
    return "exited with status " + std::to_string(WEXITSTATUS(status)) + " before answering";
  }
  return "ended before answering";
}

}  // namespace

std::string runInChildProcess(const std::function<std::string()>& work,
                              std::chrono::milliseconds timeout) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw ChildProcessError(ChildProcessError::Kind::kSystem,
                            std::string("no pipe for a child process: ") + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw ChildProcessError(ChildProcessError::Kind::kSystem,
                            std::string("no child process: ") + std::strerror(error));
  }
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], work);
  }
  ::close(fds[1]);

  std::string received;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  char block[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) break;      // cannot wait on the pipe: judge the child by how it ended
    if (ready == 0) continue;  // the deadline is checked above
    const ssize_t n = ::read(fds[0], block, sizeof block);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: it has ended
    received.append(block, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);

  int status = 0;
  pid_t waited;
  do {
    waited = ::waitpid(pid, &status, 0);
  } while (waited < 0 && errno == EINTR);
  if (timed_out) {
    throw ChildProcessError(
        ChildProcessError::Kind::kTimeout,
        "did not finish within " + std::to_string(timeout.count() / 1000) + " s and was stopped");
  }
  // A caller that ignores SIGCHLD has its children reaped for it (ECHILD): the answer alone
  // then tells whether the child finished.
  const bool exited_cleanly =
      waited < 0 ? errno == ECHILD : WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!exited_cleanly || received.empty()) {
    throw ChildProcessError(
        ChildProcessError::Kind::kDied,
        waited < 0 ? std::string("ended before answering") : describeEnd(status));
  }
  if (received[0] == kThrew) {
    throw ChildProcessError(ChildProcessError::Kind::kThrew, received.substr(1));
  }
  received.erase(0, 1);
  return received;
}

}  // namespace uavsim::sim
