// `uavsim import-osm` as a user runs it: hostile files and options exit 2 naming the file, the
// element or option and what was expected, and leave nothing behind; --scenario's inspection
// plans as sorties (plan.json).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tests/apps/cli_harness.h"
#include "tests/sim/temp_files.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using uavsim::testing::Outcome;
using uavsim::testing::slurp;

const std::string kExtract =
    std::string(UAVSIM_SHARED_DIR) + "/external/osm/liechtenstein-2013-08-03.osm.pbf";

const char* kSquare =
    "<node id=\"1\" lat=\"47.1000\" lon=\"9.5000\"/>\n<node id=\"2\" lat=\"47.1000\" "
    "lon=\"9.5002\"/>\n<node id=\"3\" lat=\"47.1002\" lon=\"9.5002\"/>\n<node id=\"4\" "
    "lat=\"47.1002\" lon=\"9.5000\"/>\n";

class ImportOsmCli : public ::testing::Test {
 protected:
  Outcome run(const std::string& args) { return uavsim::testing::runUavsim(dir_.path(), args); }
  void osm(const std::string& name, const std::string& body) {
    dir_.write(name, "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\">\n" + body +
                         "</osm>\n");
  }
  // Every path under the folder (the command's own stdout and stderr left out).
  std::set<std::string> contents() const {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_.path())) {
      const std::string rel = fs::relative(e.path(), dir_.path()).string();
      if (rel != "stdout.txt" && rel != "stderr.txt") out.insert(rel);
    }
    return out;
  }
  uavsim::testing::TempDir dir_;
};

TEST_F(ImportOsmCli, HostileInputExitsTwoNamingItAndWritesNothing) {
  osm("missing.osm", std::string(kSquare) +
                         "<way id=\"7\"><nd ref=\"1\"/><nd ref=\"99\"/><tag k=\"power\" "
                         "v=\"line\"/></way>\n");
  osm("bowtie.osm",
      std::string(kSquare) +
          "<way id=\"10\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"4\"/><nd ref=\"3\"/>"
          "<nd ref=\"1\"/><tag k=\"building\" v=\"yes\"/></way>\n");
  osm("tall.osm", std::string(kSquare) +
                      "<way id=\"11\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/>"
                      "<nd ref=\"1\"/><tag k=\"building\" v=\"yes\"/><tag k=\"height\" "
                      "v=\"1e9\"/></way>\n");
  osm("antimeridian.osm",
      "<node id=\"5\" lat=\"10.0\" lon=\"180.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<node id=\"6\" lat=\"10.001\" lon=\"179.999\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<way id=\"12\"><nd ref=\"6\"/><nd ref=\"5\"/><tag k=\"power\" v=\"line\"/></way>\n");
  osm("pole.osm",
      "<node id=\"8\" lat=\"89.99\" lon=\"10.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<node id=\"9\" lat=\"89.98\" lon=\"10.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<way id=\"13\"><nd ref=\"9\"/><nd ref=\"8\"/><tag k=\"power\" v=\"line\"/></way>\n");
  {
    std::ifstream in(kExtract, std::ios::binary);
    std::string bytes(300000, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(dir_.path() / "cut.osm.pbf", std::ios::binary) << bytes;
  }
  // A world already at --out stays as it was.
  const std::string before = "world: {name: w, bounds: {min: [0, 0, 0], max: [1, 1, 1]}}\n";
  dir_.write("worlds/w.yaml", before);
  dir_.write("worlds/d.yaml/x", "");
  const std::set<std::string> files = contents();

  const std::string box = " --bbox 47.0,9.4,47.2,9.6 --out worlds/w.yaml";
  struct Case {
    std::string args;
    std::vector<std::string> says;
  };
  const std::vector<Case> cases = {
      {"missing.osm" + box, {"missing.osm", "way 7 references node 99"}},
      {"bowtie.osm" + box, {"bowtie.osm", "way 10", "ntersect"}},
      {"tall.osm" + box, {"tall.osm", "way 11: height=1e9"}},
      {"antimeridian.osm --bbox 9.9,179.9,10.1,180 --out worlds/w.yaml",
       {"antimeridian.osm", "node 5", "antimeridian"}},
      {"pole.osm --along 13 --out worlds/w.yaml", {"pole.osm", "node 9", "pole"}},
      {"cut.osm.pbf" + box, {"cut.osm.pbf", "breaks off after"}},
      {"nothing.osm.pbf" + box, {"nothing.osm.pbf"}},
      {"tall.osm --bbox 47.2,9.4,47.0,9.6 --out worlds/w.yaml",
       {"--bbox", "expected S,W,N,E", "south must be below north"}},
      {"tall.osm --bbox 47.0,9.4,47.2 --out worlds/w.yaml", {"--bbox", "fewer than four"}},
      {"tall.osm --bbox 47.0,9.4,47.2,9.6 --along 12 --out worlds/w.yaml",
       {"exactly one of --bbox", "--along"}},
      {"tall.osm" + box + " --from-tower 2", {"--from-tower", "go with --along"}},
      {"tall.osm --bbox 47.0,9.4,47.2,9.6 --out worlds/w.txt", {"--out", "ending in .yaml"}},
      {"tall.osm --bbox 47.0,9.4,47.2,9.6 --out worlds/d.yaml", {"--out", "is a folder"}},
      {"tall.osm" + box + " --scenario s.yaml", {"--scenario", "goes with --along"}},
      {"tall.osm --along 12 --out worlds/w.yaml --scenario worlds/w.yaml",
       {"--scenario", "the same file"}},
      {"tall.osm" + box + " --seed x", {"--seed", "x"}},
      // Past 2^63 - 1 (CLI11's conversion saturated it to the largest id).
      {"tall.osm --along 99999999999999999999 --out worlds/w.yaml",
       {"--along", "expected a way id", "got '99999999999999999999'"}},
      // The whole extract: its conductors beyond the loader's capsules, refused with the estimate.
      {kExtract + " --bbox 46.78,9.39,47.53,9.68 --no-forest-trees --out worlds/w.yaml",
       {"capsules", "--allow-large"}},
  };
  for (const Case& c : cases) {
    const Outcome o = run("import-osm " + c.args);
    EXPECT_EQ(o.exit_code, 2) << c.args << "\n" << o.err;
    for (const std::string& s : c.says) EXPECT_THAT(o.err, HasSubstr(s)) << c.args;
    EXPECT_EQ(contents(), files) << c.args;
    EXPECT_EQ(slurp(dir_.path() / "worlds" / "w.yaml"), before) << c.args;
  }
}

// Three spans of the 220 kV line and their inspection: the scenario validates and plans as
// sorties, each from a take-off point beside a tower, each within the pack less the reserve.
TEST_F(ImportOsmCli, TheCorridorsInspectionPlansAsSortiesInPlanJson) {
  const Outcome imported =
      run("import-osm " + kExtract +
          " --along 1016 --buffer 60 --from-tower 141 --to-tower 144 --no-forest-trees --out "
          "worlds/c.yaml --scenario scenarios/c.yaml");
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_THAT(imported.out, HasSubstr("wrote scenarios/c.yaml"));
  const std::string text = slurp(dir_.path() / "scenarios" / "c.yaml");
  EXPECT_THAT(text, HasSubstr("world: ../worlds/c.yaml"));
  EXPECT_THAT(text, HasSubstr("circuit: line_w1016"));
  ASSERT_EQ(run("validate scenarios/c.yaml").exit_code, 0);
  const Outcome planned = run("plan scenarios/c.yaml --out p");
  ASSERT_EQ(planned.exit_code, 0) << planned.err;
  const auto plan = nlohmann::json::parse(slurp(dir_.path() / "p" / "plan.json"));
  EXPECT_EQ(plan["sortie"], 1);
  const double usable_wh = plan["sortie_model"]["usable_wh"];
  EXPECT_NEAR(usable_wh, 0.8 * plan["sortie_model"]["endurance_wh"].get<double>(), 1e-9);
  // Towers 141 to 144 of the way: 3 spans, each in exactly one sortie, in order.
  std::vector<std::string> towers;
  int spans = 0;
  for (const auto& s : plan["sorties"]) {
    EXPECT_LE(s["energy_wh"].get<double>(), usable_wh);
    EXPECT_GE(s["reserve_pct"].get<double>(), 20.0);
    EXPECT_NEAR(s["length_m"].get<double>(),
                s["transit_m"].get<double>() + s["pass_m"].get<double>(), 1e-9);
    for (const auto& t : s["towers"]) {
      if (towers.empty() || towers.back() != t.get<std::string>()) towers.push_back(t);
    }
    spans += static_cast<int>(s["spans"].size());
  }
  EXPECT_EQ(spans, 3);
  EXPECT_EQ(towers.size(), 4u);
  // The planned sortie: out, along its spans and back to its take-off point.
  const auto& first = plan["sorties"][0];
  ASSERT_TRUE(first["planned"].is_object());
  EXPECT_GE(first["planned"]["length_m"].get<double>(), first["pass_m"].get<double>());
  EXPECT_EQ(plan["path"].front(), plan["path"].back());
  EXPECT_THAT(planned.out, HasSubstr("sortie 1: take-off point"));
}

// The geodata libraries (GDAL and its hundred-odd, PROJ, GEOS) come with import-osm's module:
// `validate` starts without them, and import-osm loads them (the dynamic loader's own record of
// the files it loads, LD_DEBUG=files, which also sees what is loaded with dlopen).
TEST_F(ImportOsmCli, OnlyImportOsmLoadsTheGeodataLibraries) {
  osm("tree.osm",
      "<node id=\"20\" lat=\"47.1001\" lon=\"9.5001\"><tag k=\"natural\" v=\"tree\"/></node>\n");
  const auto loaded = [&](const std::string& name, const std::string& args) {
    const fs::path log = dir_.path() / ("ld_" + name);
    const std::string cmd = "cd '" + dir_.path().string() +
                            "' && LD_DEBUG=files LD_DEBUG_OUTPUT='" + log.string() +
                            "' '" UAVSIM_BINARY "' " + args + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << args;
    std::string files;  // one log per process: LD_DEBUG_OUTPUT.PID
    for (const auto& e : fs::directory_iterator(dir_.path())) {
      if (e.path().filename().string().rfind("ld_" + name + ".", 0) == 0) files += slurp(e.path());
    }
    return files;
  };
  const std::string validate =
      loaded("validate", "validate " + std::string(UAVSIM_SOURCE_DIR) + "/scenarios/hover.yaml");
  EXPECT_THAT(validate, HasSubstr("file=libyaml-cpp.so"));
  EXPECT_THAT(validate, Not(HasSubstr("file=libgdal.so")));
  EXPECT_THAT(validate, Not(HasSubstr("file=libproj.so")));
  EXPECT_THAT(validate, Not(HasSubstr("file=libgeos")));
  const std::string import =
      loaded("import", "import-osm tree.osm --bbox 47.0,9.4,47.2,9.6 --out worlds/t.yaml -q");
  EXPECT_THAT(import, HasSubstr("import_osm.so"));
  EXPECT_THAT(import, HasSubstr("file=libgdal.so"));
  EXPECT_TRUE(fs::exists(dir_.path() / "worlds" / "t.yaml"));
}

// A program without its module (copied away from it) says which file it cannot load, exits 1
// (an installation fault, not bad input) and writes nothing.
TEST_F(ImportOsmCli, AProgramWithoutItsModuleSaysSoAndExitsOne) {
  osm("tree.osm",
      "<node id=\"20\" lat=\"47.1001\" lon=\"9.5001\"><tag k=\"natural\" v=\"tree\"/></node>\n");
  fs::create_directories(dir_.path() / "bin");
  fs::copy_file(UAVSIM_BINARY, dir_.path() / "bin" / "uavsim");
  const std::string cmd = "cd '" + dir_.path().string() +
                          "' && bin/uavsim import-osm tree.osm --bbox 47.0,9.4,47.2,9.6 --out "
                          "worlds/t.yaml > stdout.txt 2> stderr.txt";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(dir_.path() / "stderr.txt");
  EXPECT_THAT(err, HasSubstr("cannot load the import-osm module"));
  EXPECT_THAT(err, HasSubstr(dir_.path().string()));
  EXPECT_THAT(err, HasSubstr("/import_osm.so"));
  EXPECT_FALSE(fs::exists(dir_.path() / "worlds"));
}

}  // namespace
