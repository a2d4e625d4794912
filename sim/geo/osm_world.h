#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/geo/dem.h"
#include "sim/geo/osm_reader.h"
#include "sim/model/triangle_mesh.h"

namespace uavsim::sim::geo {

// What to take from an extract (docs/osm.md "Selection"): an element is taken when every node of
// it lies in the region (a span: both its towers; a footprint: every vertex).
struct Selection {
  // --bbox S,W,N,E (degrees).
  std::optional<std::array<double, 4>> bbox;
  // --along WAY_ID --buffer M [--from-tower I --to-tower J]: within buffer_m (horizontally) of
  // the way's towers I..J (0-based node indices, inclusive; default all).
  std::optional<std::int64_t> along_way;
  double buffer_m = 100.0;
  std::optional<int> from_tower, to_tower;
};

struct ImportOptions {
  std::string world_name;
  std::string mesh_folder;  // relative to the world file: where its meshes go ("NAME")
  Selection selection;
  std::uint64_t seed = 1;    // of the forests' trees
  bool forest_trees = true;  // fill forest areas with trees (--no-forest-trees: only natural=tree)
  std::string command_line;  // written into the world's header comment
  LoadOptions load;          // the loader's limits the world must keep (--allow-large lifts them)
};

// A world file and its meshes, ready to write: `yaml` goes to the world file, each mesh to
// mesh_folder/<name> as OBJ text.
struct ImportedWorld {
  std::string yaml;
  std::vector<std::pair<std::string, std::string>> mesh_files;  // file name in mesh_folder, text
  // What was taken, for the summary the command prints and for tests.
  int towers = 0, spans = 0, power_lines = 0, buildings = 0, trees = 0, forest_trees = 0,
      aerialway_spans = 0;
  double capsules = 0.0;
};

// Builds the world (docs/osm.md). Throws LoadError naming `osm_path` and the element for what
// cannot be imported: a node at a pole or on the antimeridian, an invalid footprint, a tag out of
// range (height=1e9), a selection that takes nothing, or a world beyond the loader's input limits
// (with the estimate; --allow-large lifts them).
ImportedWorld importOsmWorld(const std::string& osm_path, const OsmExtract& extract,
                             const ImportOptions& options, const Dem* dem);

// OBJ text of a mesh, identical vertices written once (so a closed solid stays closed).
std::string objText(const TriangleMesh& mesh, const std::string& comment);

}  // namespace uavsim::sim::geo
