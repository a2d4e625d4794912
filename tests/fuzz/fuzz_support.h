#pragma once
// What every harness shares: a private folder beside the project's worlds and meshes, and
// the rule that a bad input may only end in the loader's own error.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace uavsim::fuzz {

// TMP/{scenarios,worlds-of-the-input} with TMP/worlds and TMP/meshes linking to the
// project's, so that the shipped files' relative paths resolve.
inline const std::filesystem::path& workDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("uavsim_fuzz." + std::to_string(::getpid()));
    fs::create_directories(d / "in");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(UAVSIM_SOURCE_DIR) / "worlds", d / "worlds", ec);
    fs::create_directory_symlink(fs::path(UAVSIM_SOURCE_DIR) / "meshes", d / "meshes", ec);
    return d;
  }();
  return dir;
}

// Writes the input to workDir()/in/NAME and returns the path.
inline std::string writeInput(const std::string& name, const uint8_t* data, size_t size) {
  const std::filesystem::path p = workDir() / "in" / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

// Anything but the loader's error is a finding: an internal error (exit 1) in the program.
[[noreturn]] inline void unexpected(const char* what) {
  std::fprintf(stderr, "unexpected exception (the program would exit 1): %s\n", what);
  std::abort();
}

}  // namespace uavsim::fuzz
