#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace uavsim::sim {

// tune.html, self-contained and offline, in the batch report's style, from the finished
// tune.json (`tune`): the inputs, the objective over the candidates (each candidate, the best
// so far, infeasible ones marked), each parameter against the objective, the best candidate
// beside the start, and the best against the start on fresh seeds with `uavsim compare`'s
// statistics for the metrics the objective and constraints name (link: check/compare.html).
// Every string is escaped.
std::string tuneHtml(const nlohmann::ordered_json& tune, const std::filesystem::path& out_dir);

}  // namespace uavsim::sim
