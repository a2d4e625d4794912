#include "sim/scenario/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace uavsim::sim {
namespace {

using namespace std::chrono_literals;
using Kind = ChildProcessError::Kind;

// The error runInChildProcess throws for work(); fails the test when it returns instead.
ChildProcessError failureOf(const std::function<std::string()>& work,
                            std::chrono::milliseconds timeout = 30s) {
  try {
    const std::string answer = runInChildProcess(work, timeout);
    ADD_FAILURE() << "the child answered " << answer.size() << " bytes";
  } catch (const ChildProcessError& e) {
    return e;
  }
  return ChildProcessError(Kind::kSystem, "no error");
}

TEST(ChildProcess, ReturnsTheChildsBytesExactlyAndTheCallerKeepsItsState) {
  // Larger than a pipe's buffer, with every byte value, zeros included.
  std::string expected(3 << 20, '\0');
  for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<char>(i * 7919 % 251);
  int touched_in_child = 0;
  const std::string got = runInChildProcess(
      [&] {
        touched_in_child = 1;  // the child's copy
        return expected;
      },
      30s);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(touched_in_child, 0);
  EXPECT_EQ(runInChildProcess([] { return std::string(); }, 30s), "");
}

TEST(ChildProcess, AnExceptionComesBackWithItsMessage) {
  const ChildProcessError e = failureOf(
      []() -> std::string { throw std::runtime_error("the file ends in the middle of a face"); });
  EXPECT_EQ(e.kind(), Kind::kThrew);
  EXPECT_STREQ(e.what(), "the file ends in the middle of a face");
}

TEST(ChildProcess, ACrashEndsTheChildNotTheCaller) {
  const ChildProcessError segv = failureOf([]() -> std::string {
    ::raise(SIGSEGV);
    return "unreachable";
  });
  EXPECT_EQ(segv.kind(), Kind::kDied);
  // A sanitizer reports the signal itself, then aborts or exits with a status.
  const std::string said = segv.what();
  EXPECT_TRUE(said.find("killed by signal 11 (SIGSEGV") != std::string::npos ||
              said.find("killed by signal 6 (SIGABRT") != std::string::npos ||
              said.find("exited with status") != std::string::npos)
      << said;

  const ChildProcessError abort = failureOf([]() -> std::string { std::abort(); });
  EXPECT_EQ(abort.kind(), Kind::kDied);

  const ChildProcessError quit = failureOf([]() -> std::string { ::_exit(7); });
  EXPECT_EQ(quit.kind(), Kind::kDied);
  EXPECT_STREQ(quit.what(), "exited with status 7 before answering");

  // And the caller goes on.
  EXPECT_EQ(runInChildProcess([] { return std::string("after"); }, 30s), "after");
}

TEST(ChildProcess, AChildPastItsDeadlineIsStopped) {
  const auto t0 = std::chrono::steady_clock::now();
  const ChildProcessError e = failureOf(
      []() -> std::string {
        std::this_thread::sleep_for(600s);
        return "late";
      },
      200ms);
  EXPECT_EQ(e.kind(), Kind::kTimeout);
  // Stopped at the deadline, not after the child's 600 s (a bound, not a speed measurement).
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 60s);
}

TEST(ChildProcess, ThreadsRunChildrenAtTheSameTimeAndEachGetsItsOwnAnswer) {
  std::vector<std::string> answers(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&answers, t] {
      answers[t] = runInChildProcess(
          [t] {
            std::this_thread::sleep_for(50ms);
            return std::string(100000 + t, static_cast<char>('a' + t));
          },
          30s);
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) {
    EXPECT_EQ(answers[t], std::string(100000 + t, static_cast<char>('a' + t)));
  }
}

}  // namespace
}  // namespace uavsim::sim
