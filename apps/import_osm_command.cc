#include "apps/import_osm_command.h"

#include <dlfcn.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <limits>

namespace uavsim::apps {
namespace fs = std::filesystem;

CLI::App* addImportOsmCommand(CLI::App& app, ImportOsmOptions& o) {
  CLI::App* c =
      app.add_subcommand("import-osm", "Make a world from an OpenStreetMap extract (docs/osm.md)");
  c->add_option("file", o.osm_path, "OpenStreetMap file (.osm.pbf, .osm, .osm.bz2)")->required();
  c->add_option("--out", o.out_path, "World file to write (its meshes go to a folder beside it)")
      ->required();
  c->add_option("--bbox", o.bbox, "Take what lies in S,W,N,E (degrees)");
  // Checked on the text: CLI11's conversion saturates an id past 2^63 - 1 to the largest.
  const CLI::Validator way_id(
      [](std::string& text) {
        long long id = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, id);
        if (ec == std::errc() && ptr == end && id >= 1) return std::string();
        return "expected a way id, an integer in [1, " +
               std::to_string(std::numeric_limits<long long>::max()) + "], got '" + text + "'";
      },
      "WAY_ID");
  c->add_option("--along", o.along, "Take a corridor along this power line (way id)")
      ->check(way_id);
  c->add_option("--buffer", o.buffer_m, "With --along: the corridor's half-width, metres (100)")
      ->check(CLI::Range(1.0, 100000.0));
  c->add_option("--from-tower", o.from_tower, "With --along: the first tower (0-based node index)")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  c->add_option("--to-tower", o.to_tower, "With --along: the last tower (0-based node index)")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()));
  c->add_option("--dem", o.dem_path, "Terrain: a raster GDAL reads (GeoTIFF, SRTM .hgt, ...)");
  c->add_option("--scenario", o.scenario_path,
                "With --along: also write an inspection scenario of the line's stretch, flown as "
                "sorties from a take-off point beside each tower (docs/osm.md)");
  c->add_option("--reserve-pct", o.reserve_pct,
                "With --scenario: the scenario's mission.reserve_pct (default 20)")
      ->check(CLI::Range(0.0, 99.999));
  c->add_option("--seed", o.seed, "Seed of the forests' trees (default 1)");
  c->add_flag("--no-forest-trees", o.no_forest_trees,
              "Leave forest areas empty (natural=tree nodes are still taken)");
  c->add_flag("--quiet,-q", o.quiet, "No progress messages on stderr");
  return c;
}

int importOsmCommand(const ImportOsmOptions& options) {
  // The module sits at UAVSIM_MODULE_DIR from the program's own folder, in the build tree as
  // when installed (apps/import_osm/CMakeLists.txt).
  std::error_code ec;
  const fs::path module =
      (fs::read_symlink("/proc/self/exe", ec).parent_path() / UAVSIM_MODULE_DIR / "import_osm.so")
          .lexically_normal();
  // RTLD_NOW: a symbol it lacks is reported here, not halfway through an import.
  void* handle = ::dlopen(module.c_str(), RTLD_NOW | RTLD_LOCAL);
  const auto entry =
      handle ? reinterpret_cast<ImportOsmEntry>(::dlsym(handle, "uavsim_import_osm")) : nullptr;
  if (entry == nullptr) {
    const char* why = ::dlerror();
    std::cerr << "uavsim import-osm: error: cannot load the import-osm module: "
              << (why ? why : module.string() + ": no entry uavsim_import_osm")
              << " (it is installed with the program; reinstall uavsim)\n";
    return 1;
  }
  return entry(options);
}

}  // namespace uavsim::apps
