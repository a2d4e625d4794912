#include "sim/batch/batch_manifest.h"

#include "sim/report/version.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/base/random_streams.h"
#include "sim/report/shell_quote.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

constexpr const char* kFormat = "uavsim-batch-1";

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, 0, "cannot read the file to hash it");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string hex64(std::uint64_t v) {
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(v));
  return hex;
}

nlohmann::ordered_json vehicleJson(const BatchVehicle& v) {
  nlohmann::ordered_json j;
  j["value"] = v.value;
  j["preset"] = v.preset;
  j["mass_kg"] = v.mass_kg;
  j["arm_length_m"] = v.arm_length_m;
  j["rotor_radius_m"] = v.rotor_radius_m;
  j["max_rotor_thrust_N"] = v.max_rotor_thrust_N;
  j["battery"] = nullptr;
  if (v.battery_cells && v.battery_capacity_mah) {
    j["battery"] = {{"cells", *v.battery_cells}, {"capacity_mah", *v.battery_capacity_mah}};
  }
  return j;
}

BatchVehicle vehicleFromJson(const nlohmann::json& j) {
  BatchVehicle v;
  v.value = j.at("value").get<std::string>();
  v.preset = j.at("preset").get<std::string>();
  v.mass_kg = j.at("mass_kg").get<double>();
  v.arm_length_m = j.at("arm_length_m").get<double>();
  v.rotor_radius_m = j.at("rotor_radius_m").get<double>();
  v.max_rotor_thrust_N = j.at("max_rotor_thrust_N").get<double>();
  if (const nlohmann::json& b = j.at("battery"); !b.is_null()) {
    v.battery_cells = b.at("cells").get<int>();
    v.battery_capacity_mah = b.at("capacity_mah").get<double>();
  }
  return v;
}

}  // namespace

std::string BatchManifest::toJson() const {
  nlohmann::ordered_json j;
  j["format"] = kFormat;
  j["scenario"] = scenario;
  j["scenario_file"] = scenario_file;
  j["scenario_path"] = scenario_path;
  j["scenario_path_from_folder"] = scenario_path_from_folder;
  j["world"] = world;
  j["min_clearance_m"] = min_clearance_m;
  j["sets"] = sets;
  j["content_hash"] = content_hash;
  j["seed"] = seed;
  j["runs"] = runs;
  j["shard"] = {shard_index, shard_count};
  j["columns"] = columns;
  j["vehicle"] = nlohmann::ordered_json::array();
  for (const BatchVehicle& v : vehicles) j["vehicle"].push_back(vehicleJson(v));
  j["uavsim_version"] = version();  // the build that last wrote the folder
  j["git_commit"] = gitCommit();
  return j.dump(2) + "\n";
}

BatchManifest BatchManifest::fromJson(const std::string& text, const std::string& file) {
  BatchManifest m;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format") != kFormat) {
      throw LoadError(file, 0, 0,
                      "not a batch manifest of this version (format " + j.at("format").dump() +
                          ", expected " + kFormat + ")");
    }
    m.scenario = j.at("scenario").get<std::string>();
    m.scenario_file = j.at("scenario_file").get<std::string>();
    m.scenario_path = j.value("scenario_path", std::string());
    m.scenario_path_from_folder = j.value("scenario_path_from_folder", std::string());
    m.world = j.at("world").get<std::string>();
    m.min_clearance_m = j.at("min_clearance_m").get<double>();
    m.sets = j.at("sets").get<std::vector<std::string>>();
    m.content_hash = j.at("content_hash").get<std::string>();
    m.seed = j.at("seed").get<std::uint64_t>();
    m.runs = j.at("runs").get<std::int64_t>();
    m.shard_index = j.at("shard").at(0).get<int>();
    m.shard_count = j.at("shard").at(1).get<int>();
    m.columns = j.at("columns").get<std::string>();
    m.git_commit = j.value("git_commit", std::string());
    if (j.contains("vehicle")) {
      for (const nlohmann::json& v : j.at("vehicle")) m.vehicles.push_back(vehicleFromJson(v));
    }
  } catch (const nlohmann::json::exception& e) {
    throw LoadError(file, 0, 0, std::string("unreadable batch manifest: ") + e.what());
  }
  if (m.shard_count < 1 || m.shard_index < 0 || m.shard_index >= m.shard_count || m.runs < 1) {
    throw LoadError(file, 0, 0, "unreadable batch manifest: bad shard or runs");
  }
  for (std::size_t k = 0; k < m.sets.size(); ++k) {
    try {
      parseOverride(m.sets[k]);
    } catch (const LoadError& e) {
      throw LoadError(file, 0, 0, "sets." + std::to_string(k) + ": " + e.what());
    }
  }
  return m;
}

BatchManifest BatchManifest::read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError(file.string(), 0, 0, "cannot read the batch manifest");
  // A manifest is a few kilobytes (its --set values and columns): bounded before it is read.
  constexpr std::uintmax_t kMaxManifestBytes = 16u << 20;
  std::error_code ec;
  if (const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
      !ec && bytes > kMaxManifestBytes) {
    throw LoadError(
        file.string(), 0, 0,
        "is " + std::to_string(bytes) + " bytes: not a batch manifest (at most 16 MiB)");
  }
  std::stringstream s;
  s << in.rdbuf();
  return fromJson(s.str(), file.string());
}

std::int64_t BatchManifest::shardRuns() const {
  return runs / shard_count + (shard_index < runs % shard_count ? 1 : 0);
}

void setScenarioPaths(BatchManifest& m, const std::filesystem::path& file,
                      const std::filesystem::path& folder) {
  const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
  m.scenario_path = absolute.string();
  m.scenario_path_from_folder =
      absolute.lexically_relative(std::filesystem::absolute(folder).lexically_normal()).string();
}

std::filesystem::path locateScenarioFile(const BatchManifest& m,
                                         const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> tried;
  if (!m.scenario_path.empty()) tried.emplace_back(m.scenario_path);
  if (!m.scenario_path_from_folder.empty()) tried.push_back(folder / m.scenario_path_from_folder);
  tried.emplace_back(m.scenario_file);
  std::string list;
  for (const std::filesystem::path& p : tried) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p;
    list += (list.empty() ? "" : ", ") + p.string();
  }
  throw LoadError(folder.string(), 0, 0,
                  "its scenario file (manifest.json) is at none of " + list +
                      "; compare reads it for the mission and the random obstacles");
}

std::string fileContentHash(const std::string& path) { return hex64(fnv1a64(fileBytes(path))); }

std::string batchContentHash(const Scenario& base, const std::vector<Override>& sets) {
  std::string bytes = fileBytes(base.file);
  bytes += '\0';
  bytes += fileBytes(base.world.file);
  for (const Override& o : sets) {
    bytes += '\0';
    bytes += o.key + "=" + o.value;
  }
  return hex64(fnv1a64(bytes));
}

void requireSameBatch(const BatchManifest& e, const BatchManifest& w, const std::string& where,
                      bool same_shard) {
  const auto refuse = [&](const std::string& what) {
    throw LoadError(where, 0, 0,
                    "holds another batch (" + what +
                        "); give another --out, or delete the folder to start this batch anew");
  };
  if (e.seed != w.seed) {
    refuse("base seed " + std::to_string(e.seed) + " there, " + std::to_string(w.seed) + " here");
  }
  if (e.runs != w.runs) {
    refuse(std::to_string(e.runs) + " runs there, " + std::to_string(w.runs) + " here");
  }
  if (same_shard && (e.shard_index != w.shard_index || e.shard_count != w.shard_count)) {
    refuse("shard " + std::to_string(e.shard_index) + "/" + std::to_string(e.shard_count) +
           " there, " + std::to_string(w.shard_index) + "/" + std::to_string(w.shard_count) +
           " here");
  }
  if (e.content_hash != w.content_hash) {
    refuse("scenario '" + e.scenario + "' with content hash " + e.content_hash + " there, '" +
           w.scenario + "' with " + w.content_hash +
           " here: the scenario file, its world file or the --set values differ");
  }
  if (e.columns != w.columns) refuse("its runs.csv was written by a build with other columns");
}

std::string batchCommandLine(const BatchManifest& m) {
  std::string command = "uavsim batch " + shellQuote(m.scenario_file);
  for (const std::string& s : m.sets) command += " --set " + shellQuote(s);
  if (m.shard_count > 1) {
    command += " --shard " + std::to_string(m.shard_index) + "/" + std::to_string(m.shard_count);
  }
  return command;
}

std::string replayCommand(const BatchManifest& m, std::int64_t run) {
  std::string command = "uavsim run " + shellQuote(m.scenario_file);
  for (const std::string& s : m.sets) command += " --set " + shellQuote(s);
  return command + " --batch-run " + std::to_string(run);
}

}  // namespace uavsim::sim
