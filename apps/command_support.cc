#include "apps/command_support.h"

#include <cctype>

namespace uavsim::apps {

std::vector<sim::Override> parseSets(const std::vector<std::string>& sets) {
  std::vector<sim::Override> overrides;
  for (const std::string& s : sets) overrides.push_back(sim::parseOverride(s));
  return overrides;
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
