// `uavsim import-osm`'s work, built as a module the program loads only for that command
// (apps/import_osm_command.cc): the geodata libraries it links are loaded with it.
#include "apps/import_osm_command.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <type_traits>

#include "apps/command_support.h"
#include "sim/geo/inspection_scenario.h"
#include "sim/geo/local_frame.h"
#include "sim/geo/osm_world.h"
#include "sim/mission/mission_geometry.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"

namespace uavsim::apps {
namespace fs = std::filesystem;

namespace {

std::array<double, 4> parseBbox(const std::string& text) {
  std::array<double, 4> b{};
  std::stringstream in(text);
  std::string part;
  int k = 0;
  const auto bad = [&](const std::string& why) {
    throw sim::LoadError("--bbox", 0, 0,
                         "expected S,W,N,E in degrees (south < north in [-90, 90], west < east "
                         "in [-180, 180]), got '" +
                             text + "': " + why);
  };
  while (std::getline(in, part, ',')) {
    if (k == 4) bad("more than four numbers");
    std::size_t used = 0;
    try {
      b[k] = std::stod(part, &used);
    } catch (const std::exception&) {
      bad("'" + part + "' is not a number");
    }
    if (used != part.size() || !std::isfinite(b[k])) bad("'" + part + "' is not a number");
    ++k;
  }
  if (k != 4) bad("fewer than four numbers");
  if (!(b[0] >= -90 && b[2] <= 90 && b[0] < b[2])) bad("south must be below north, in [-90, 90]");
  if (!(b[1] >= -180 && b[3] <= 180 && b[1] < b[3])) {
    bad("west must be below east, in [-180, 180] (a box across the antimeridian is not taken)");
  }
  return b;
}

// The inspection scenario to write beside the world (--scenario).
struct ScenarioRequest {
  fs::path path;
  sim::geo::InspectionScenarioOptions options;
  const sim::geo::Dem* dem = nullptr;
  sim::LoadOptions load;  // of the check that it loads
};

// A margin on the longest sortie's estimated time for the scenario's sim.max_time (chosen).
constexpr double kMaxTimeFactor = 1.5;

// The scenario of `request` for the world loaded from the staging folder, checked by loading it
// (staged beside the world, naming it by its staged path); its text names the world as it will be.
std::string stagedScenario(const fs::path& out, const fs::path& staged_world, sim::World world,
                           ScenarioRequest request) {
  sim::geo::InspectionScenarioOptions& o = request.options;
  std::unique_ptr<sim::geo::LocalFrame> frame;
  if (request.dem != nullptr && world.geo) {
    frame = std::make_unique<sim::geo::LocalFrame>(
        sim::geo::LatLon{world.geo->lat_deg, world.geo->lon_deg}, world.geo->alt_m);
    o.ground_z = [&](const Eigen::Vector2d& xy) -> std::optional<double> {
      const std::optional<double> h = request.dem->height_m(frame->toGeodetic(xy));
      if (!h) return std::nullopt;
      return *h - world.geo->alt_m;
    };
  }
  world.file = out.string();
  const fs::path scenario_dir = fs::absolute(request.path).parent_path();
  o.world_path = fs::absolute(staged_world).string();
  sim::geo::InspectionScenario made = sim::geo::inspectionScenario(world, o);
  const fs::path check = staged_world.parent_path() / ("check_" + request.path.filename().string());
  { std::ofstream(check, std::ios::binary | std::ios::trunc) << made.yaml; }
  double longest_s = 0.0;
  try {
    const sim::Scenario s = sim::loadMission(check.string(), {}, request.load);
    for (const sim::Sortie& sortie : s.mission.sorties.sorties)
      longest_s = std::max(longest_s, sortie.time_s);
  } catch (const sim::LoadError& e) {
    throw sim::LoadError(
        request.path.string(), 0, 0,
        std::string("the inspection scenario made for the world does not load: ") + e.what());
  }
  o.max_time_s = 60.0 * std::ceil(kMaxTimeFactor * longest_s / 60.0);
  o.world_path = fs::absolute(out).lexically_relative(scenario_dir).generic_string();
  return sim::geo::inspectionScenario(world, o).yaml;
}

// Writes the world file and its mesh folder beside it (and the inspection scenario): first into
// a staging folder, then the world (and the scenario) is loaded from there (as `validate` would),
// and only then moved into place.
void writeWorld(const fs::path& out, const std::string& mesh_folder,
                const sim::geo::ImportedWorld& world, const ScenarioRequest* scenario,
                const sim::LoadOptions& load) {
  const fs::path dir = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path stage =
      dir / ("." + out.filename().string() + ".import." + std::to_string(::getpid()));
  fs::remove_all(stage, ec);
  struct Cleanup {
    std::vector<fs::path> paths;
    ~Cleanup() {
      std::error_code e;
      for (const fs::path& p : paths) fs::remove_all(p, e);
    }
  } cleanup{{stage}};
  if (!fs::create_directories(stage / mesh_folder, ec)) {
    throw std::runtime_error("cannot create '" + (stage / mesh_folder).string() +
                             "': " + ec.message());
  }
  const auto write = [](const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write '" + p.string() + "'");
  };
  write(stage / out.filename(), world.yaml);
  for (const auto& [name, text] : world.mesh_files) write(stage / mesh_folder / name, text);
  sim::World loaded;
  try {
    loaded = sim::loadWorld((stage / out.filename()).string(), load);
  } catch (const sim::LoadError& e) {
    throw std::runtime_error(std::string("the imported world does not load: ") + e.what());
  }
  fs::path scenario_stage;
  if (scenario != nullptr) {
    const std::string text =
        stagedScenario(out, stage / out.filename(), std::move(loaded), *scenario);
    const fs::path sdir =
        scenario->path.parent_path().empty() ? fs::path(".") : scenario->path.parent_path();
    fs::create_directories(sdir, ec);
    scenario_stage =
        sdir / ("." + scenario->path.filename().string() + ".import." + std::to_string(::getpid()));
    cleanup.paths.push_back(scenario_stage);
    write(scenario_stage, text);
  }
  // Into place: the old mesh folder out of the way first, so none of its files stay behind.
  const fs::path meshes = dir / mesh_folder;
  const fs::path old = dir / ("." + mesh_folder + ".old." + std::to_string(::getpid()));
  if (fs::exists(meshes, ec)) fs::rename(meshes, old, ec);
  fs::rename(stage / mesh_folder, meshes, ec);
  if (ec)
    throw std::runtime_error("cannot move the meshes into '" + meshes.string() +
                             "': " + ec.message());
  fs::rename(stage / out.filename(), out, ec);
  if (ec) throw std::runtime_error("cannot write '" + out.string() + "': " + ec.message());
  fs::remove_all(old, ec);
  if (scenario != nullptr) {
    fs::rename(scenario_stage, scenario->path, ec);
    if (ec)
      throw std::runtime_error("cannot write '" + scenario->path.string() + "': " + ec.message());
  }
}

int importOsm(const ImportOsmOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  sim::geo::ImportOptions options;
  options.load = o.load;
  if (o.bbox.empty() == (o.along < 0)) {
    throw sim::LoadError("import-osm", 0, 0,
                         "give exactly one of --bbox S,W,N,E and --along WAY_ID");
  }
  if (!o.bbox.empty()) {
    if (o.from_tower >= 0 || o.to_tower >= 0) {
      throw sim::LoadError("--from-tower", 0, 0, "--from-tower and --to-tower go with --along");
    }
    options.selection.bbox = parseBbox(o.bbox);
  } else {
    options.selection.along_way = o.along;
    options.selection.buffer_m = o.buffer_m;
    if (o.from_tower >= 0) options.selection.from_tower = o.from_tower;
    if (o.to_tower >= 0) options.selection.to_tower = o.to_tower;
  }
  const fs::path out(o.out_path);
  if (out.extension() != ".yaml" && out.extension() != ".yml") {
    throw sim::LoadError("--out", 0, 0,
                         "expected a world file name ending in .yaml, got '" + o.out_path + "'");
  }
  std::error_code ec;
  if (fs::is_directory(out, ec)) {
    throw sim::LoadError("--out", 0, 0, "'" + o.out_path + "' is a folder; expected a world file");
  }
  options.world_name = out.stem().string();
  for (char& c : options.world_name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
  }
  options.mesh_folder = options.world_name;
  options.seed = parseUnsigned("--seed", o.seed);
  options.command_line = o.command_line;
  options.forest_trees = !o.no_forest_trees;

  std::optional<ScenarioRequest> scenario;
  if (!o.scenario_path.empty()) {
    if (o.along < 0)
      throw sim::LoadError("--scenario", 0, 0, "--scenario goes with --along WAY_ID");
    const fs::path sp(o.scenario_path);
    if (sp.extension() != ".yaml" && sp.extension() != ".yml") {
      throw sim::LoadError(
          "--scenario", 0, 0,
          "expected a scenario file name ending in .yaml, got '" + o.scenario_path + "'");
    }
    if (fs::is_directory(sp, ec)) {
      throw sim::LoadError("--scenario", 0, 0,
                           "'" + o.scenario_path + "' is a folder; expected a scenario file");
    }
    if (fs::absolute(sp).lexically_normal() == fs::absolute(out).lexically_normal()) {
      throw sim::LoadError("--scenario", 0, 0,
                           "the scenario and the world (--out) are the same file");
    }
    scenario.emplace();
    scenario->path = sp;
    scenario->load = o.load;
    scenario->options.name = sp.stem().string();
    scenario->options.circuit = "line_w" + std::to_string(o.along);
    scenario->options.reserve_pct = o.reserve_pct;
    scenario->options.header =
        "# yaml-language-server: $schema=../docs/uavsim.schema.json\n# The inspection of circuit "
        "line_w" +
        std::to_string(o.along) +
        " as sorties from a take-off point beside each tower (docs/osm.md, \"The inspection\n"
        "# scenario\"). Data (c) OpenStreetMap contributors, ODbL 1.0.\n# Made by " +
        o.command_line + "\n";
  }
  const sim::geo::OsmExtract extract = sim::geo::readOsm(o.osm_path);
  std::unique_ptr<sim::geo::Dem> dem;
  if (!o.dem_path.empty()) dem = std::make_unique<sim::geo::Dem>(o.dem_path, o.load);
  const sim::geo::ImportedWorld world =
      sim::geo::importOsmWorld(o.osm_path, extract, options, dem.get());
  if (scenario) scenario->dem = dem.get();
  writeWorld(out, options.mesh_folder, world, scenario ? &*scenario : nullptr, o.load);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet) {
    std::cerr << "import-osm: " << world.towers << " towers, " << world.spans << " spans of "
              << world.power_lines << " lines, " << world.buildings << " buildings, " << world.trees
              << " trees and " << world.forest_trees << " forest trees, " << world.aerialway_spans
              << " aerialway spans (" << world.mesh_files.size() << " meshes) in " << seconds
              << " s\n";
    if (!extract.incomplete_relations.empty()) {
      std::cerr << "import-osm: " << extract.incomplete_relations.size()
                << " multipolygon relations left out: the file lacks some of their members\n";
    }
  }
  std::cout << "wrote " << out.string() << " and "
            << (out.parent_path() / options.mesh_folder).string() << "/\n";
  if (scenario) std::cout << "wrote " << scenario->path.string() << "\n";
  return 0;
}

}  // namespace

}  // namespace uavsim::apps

// The module's one entry (apps/import_osm_command.h); exceptions reach the program's handlers.
extern "C" int uavsim_import_osm(const uavsim::apps::ImportOsmOptions& options) {
  return uavsim::apps::importOsm(options);
}
static_assert(std::is_same_v<decltype(&uavsim_import_osm), uavsim::apps::ImportOsmEntry>);
