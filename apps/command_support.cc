#include "apps/command_support.h"

#include <signal.h>

#include <cctype>
#include <charconv>

#include "sim/report/run_outputs.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"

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

std::string runHelpFooter() {
  std::string h =
      "Exit codes:\n"
      "  0  the command did its work (a flight that failed is still a result: see success in\n"
      "     summary.json)\n"
      "  1  an internal failure\n"
      "  2  bad input or usage (FILE:LINE:COL: error: KEY: what is expected); nothing written\n"
      "Writes into --out (default out/<scenario name>/):\n";
  for (const sim::RunOutputFile& f : sim::kRunOutputFiles) {
    std::string name(f.name);
    name.resize(16, ' ');
    h += "  " + name + std::string(f.what);
    if (!f.when.empty()) h += " (" + std::string(f.when) + ")";
    h += "\n";
  }
  h += "Planners (planner.type, or --set planner.type=NAME):\n ";
  for (const auto& [name, type] : sim::kPlannerTypeNames) h += " " + std::string(name);
  return h + "\n";
}

}  // namespace uavsim::apps
