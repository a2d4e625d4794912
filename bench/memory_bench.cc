// Peak memory of one `uavsim run` of every shipped scenario, as a user sees it: the command is
// started as a child process and its peak resident set (wait4's ru_maxrss) is reported, with the
// child's CPU time. Target: at most 200 MB each.
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

void BM_RunPeakMemory(benchmark::State& state, const std::string& file) {
  const std::string binary = UAVSIM_BINARY_DIR "/apps/uavsim";
  const std::string scenario = std::string(UAVSIM_SOURCE_DIR "/scenarios/") + file;
  const fs::path out = fs::temp_directory_path() / ("uavsim_memory_bench_" + file);
  double peak_MB = 0.0, cpu_s = 0.0;
  for (auto _ : state) {
    std::vector<std::string> args = {binary, "run", scenario, "--out", out.string(), "-q"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start uavsim");
      break;
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) > 1) state.SkipWithError("uavsim run failed");
    peak_MB = std::max(peak_MB, static_cast<double>(usage.ru_maxrss) / 1024.0);
    cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  }
  fs::remove_all(out);
  state.counters["peak_rss_MB"] = peak_MB;
  state.counters["child_cpu_s"] = cpu_s;
}

// Every shipped scenario, in name order: the folder is the list.
[[maybe_unused]] const bool kRegistered = [] {
  std::vector<std::string> files;
  for (const fs::directory_entry& e : fs::directory_iterator(UAVSIM_SOURCE_DIR "/scenarios")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    benchmark::RegisterBenchmark(("BM_RunPeakMemory/" + fs::path(file).stem().string()).c_str(),
                                 [file](benchmark::State& state) { BM_RunPeakMemory(state, file); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  }
  return true;
}();
}  // namespace
