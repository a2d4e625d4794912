#include "apps/command_support.h"

#include <signal.h>

#include <cctype>
#include <charconv>

#include "sim/scenario/load_error.h"

namespace uavsim::apps {

std::vector<sim::Override> parseSets(const std::vector<std::string>& sets) {
  std::vector<sim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(sim::parseOverride(s));
  return overrides;
}

std::uint64_t parseUnsigned(const std::string& flag, const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const bool digits = !text.empty() && std::isdigit(static_cast<unsigned char>(text[0]));
  if (!digits || ec != std::errc() || ptr != end) {
    throw sim::LoadError(flag + " " + text, 0, 0,
                         "expected an integer in [0, 2^64 - 1], got '" + text + "'");
  }
  return value;
}

void checkOutputFolder(const std::filesystem::path& dir, const std::string& flag,
                       const std::vector<std::string>& files) {
  if (dir.empty()) throw sim::LoadError(flag, 0, 0, "expected a folder, got an empty string");
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(dir, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_directory(status)) {
    throw sim::LoadError(flag + " " + dir.string(), 0, 0,
                         "names an existing file that is not a folder; name a folder");
  }
  if (std::filesystem::exists(status)) {
    // A file's place taken by a folder would only be found after the work, when renaming.
    for (const std::string& name : files) {
      if (std::filesystem::is_directory(std::filesystem::symlink_status(dir / name, ec))) {
        throw sim::LoadError(flag + " " + dir.string(), 0, 0,
                             "holds a folder named '" + name + "' where this command writes " +
                                 "its file " + name + ": move it away or give another " + flag);
      }
    }
    return;
  }
  // A folder that cannot be made (no permission, a name too long, a symlink loop, a file on the
  // way) is refused before anything is flown: it is made, then taken away again, from its first
  // parent known to be missing (read without error), so that only folders made here go.
  std::filesystem::path first_missing = dir;
  while (first_missing.has_parent_path() && first_missing.parent_path() != first_missing) {
    const bool missing = !std::filesystem::exists(first_missing.parent_path(), ec) && !ec;
    if (!missing) break;
    first_missing = first_missing.parent_path();
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw sim::LoadError(flag + " " + dir.string(), 0, 0,
                         "cannot create this folder: " + ec.message());
  }
  std::filesystem::remove_all(first_missing, ec);
}

namespace {

std::atomic<int> g_stop_signal{0};

extern "C" void onStopSignal(int signal) { g_stop_signal.store(signal); }

}  // namespace

const std::atomic<int>& installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
  return g_stop_signal;
}

std::filesystem::path outputDir(const std::string& out_dir, const std::string& scenario_name) {
  if (!out_dir.empty()) return out_dir;
  std::string folder;
  for (char c : scenario_name) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    folder += safe ? c : '_';
  }
  if (folder.empty() || folder == "." || folder == "..") folder = "scenario";
  return std::filesystem::path("out") / folder;
}

}  // namespace uavsim::apps
