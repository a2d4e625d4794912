#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/report/batch_report_html.h"
#include "sim/scenario/override.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// manifest.json of a batch's output folder: which batch the folder holds, so that a
// re-run resumes only the same batch and merge joins only shards of one batch.
struct BatchManifest {
  std::string scenario;           // its name
  std::string world;              // its world\'s name (for the report)
  double min_clearance_m = 0.5;   // success.min_clearance (for the report)
  std::string scenario_file;      // as given on the command line (for replay commands)
  // Where that file is, so that a batch can be compared from any folder: absolute, and
  // relative to the folder holding the manifest (a checkout moved with its outputs); empty in
  // manifests written before they were kept.
  std::string scenario_path;
  std::string scenario_path_from_folder;
  std::vector<std::string> sets;  // the --set arguments, KEY=VALUE, in order
  std::string content_hash;       // batchContentHash()
  std::uint64_t seed = 0;         // the base seed (monte_carlo.seed)
  std::int64_t runs = 0;          // of the whole batch (all shards)
  int shard_index = 0;
  int shard_count = 1;
  std::string columns;  // the runs.csv header this build writes
  // `vehicle`: the base's vehicle, or one per value of a choice of vehicle.preset (empty in
  // manifests written before it was kept).
  std::vector<BatchVehicle> vehicles;
  std::string git_commit;  // of the build that last wrote the folder (read back; empty: unknown)

  std::string toJson() const;
  // Throws LoadError (naming `file`) for a manifest this build does not read.
  static BatchManifest fromJson(const std::string& text, const std::string& file);
  static BatchManifest read(const std::filesystem::path& file);

  // Whether run `index` of the batch belongs to this shard: index mod count == shard.
  bool inShard(std::int64_t index) const { return index % shard_count == shard_index; }
  // How many runs the shard holds.
  std::int64_t shardRuns() const;
};

// Sets scenario_path and scenario_path_from_folder for the scenario file `file` (as given,
// relative to the current folder) and a manifest written into `folder`.
void setScenarioPaths(BatchManifest& manifest, const std::filesystem::path& file,
                      const std::filesystem::path& folder);

// The scenario file of the batch whose manifest.json is in `folder`, as it can be read from
// here: its absolute path, else its path from the folder, else the path as given on the batch's
// command line (from the current folder). Throws LoadError naming the folder and the paths
// tried when none is a file.
std::filesystem::path locateScenarioFile(const BatchManifest& manifest,
                                         const std::filesystem::path& folder);

// 64-bit FNV-1a (hex) of a file's bytes. Throws LoadError naming the file when it cannot be
// read.
std::string fileContentHash(const std::string& path);

// 64-bit FNV-1a (hex) over the bytes of the scenario file, of its world file and of
// each --set, separated by NUL bytes: equal hashes mean the same inputs. (Mesh and
// voxel files are not hashed: a batch is not protected against their editing.)
std::string batchContentHash(const Scenario& base, const std::vector<Override>& sets);

// Refuses (LoadError located at `where`, saying what differs and what to do) when
// `existing` is not the batch `wanted`; `same_shard` also compares the shard.
void requireSameBatch(const BatchManifest& existing, const BatchManifest& wanted,
                      const std::string& where, bool same_shard);

// `uavsim batch FILE --set ... [--shard K/M]`: the command that reproduces the batch.
std::string batchCommandLine(const BatchManifest& manifest);

// `uavsim run FILE --set ... --batch-run K`, quoted for a POSIX shell.
std::string replayCommand(const BatchManifest& manifest, std::int64_t run);

}  // namespace uavsim::sim
