#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/scenario/override.h"

namespace uavsim::apps {

// The overrides of `--set KEY=VALUE` arguments; throws sim::LoadError.
std::vector<sim::Override> parseSets(const std::vector<std::string>& sets);

// `--out`, or out/<scenario name>/ with the name made a safe folder name.
std::filesystem::path outputDir(const std::string& out_dir, const std::string& scenario_name);

}  // namespace uavsim::apps
