#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include "sim/scenario/input_limits.h"

namespace uavsim::apps {

struct ImportOsmOptions {
  std::string osm_path;
  std::string out_path;  // the world file; its meshes go to a folder of its stem beside it
  std::string bbox;      // "S,W,N,E"
  long long along = -1;  // a power line's way id
  double buffer_m = 100.0;
  int from_tower = -1, to_tower = -1;
  std::string dem_path;
  std::string scenario_path;  // with --along: an inspection scenario of the imported stretch
  double reserve_pct = 20.0;  // its mission.reserve_pct
  std::string seed = "1";
  bool no_forest_trees = false;
  bool quiet = false;
  std::string command_line;  // for the world's header comment
  sim::LoadOptions load;     // --allow-large
};

// Adds `import-osm` and its options to `app`.
CLI::App* addImportOsmCommand(CLI::App& app, ImportOsmOptions& options);

// `uavsim import-osm`: a world from an OpenStreetMap extract (docs/osm.md). The world file and
// its mesh folder appear whole, and only after the world loads as `validate` loads it; on bad
// input nothing is written. With --scenario, the inspection scenario too, loaded (as `validate`
// would) before either file is moved into place. Throws sim::LoadError.
// The work is done by the module import_osm.so (apps/import_osm/), loaded here, so that only
// this command loads the geodata libraries; 1 with a message when the module cannot be loaded.
int importOsmCommand(const ImportOsmOptions& options);

// The module's entry, extern "C" int uavsim_import_osm(const ImportOsmOptions&).
using ImportOsmEntry = int (*)(const ImportOsmOptions&);

}  // namespace uavsim::apps
