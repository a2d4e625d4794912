// import-osm against the extract itself: counts from an independent read (osmium-tool's XML of
// the same box, parsed here with a regex), geodesic span lengths and footprint areas from PROJ's
// geodesic routines, and hostile inputs.
#include <gdal_priv.h>
#include <geodesic.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "sim/geo/dem.h"
#include "sim/geo/local_frame.h"
#include "sim/geo/osm_reader.h"
#include "sim/geo/osm_world.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/mesh_inside.h"
#include "sim/scenario/mesh_loader.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim::geo {
namespace {
namespace fs = std::filesystem;

const std::string kExtract =
    std::string(UAVSIM_SHARED_DIR) + "/external/osm/liechtenstein-2013-08-03.osm.pbf";

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("uavsim_osm_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Writes an imported world as the command does (without its staging) and loads it.
World writeAndLoad(const ImportedWorld& w, const fs::path& dir, const std::string& name) {
  fs::create_directories(dir / name);
  std::ofstream(dir / (name + ".yaml")) << w.yaml;
  for (const auto& [file, text] : w.mesh_files) std::ofstream(dir / name / file) << text;
  return loadWorld((dir / (name + ".yaml")).string());
}

ImportedWorld importBox(const std::string& path, std::array<double, 4> bbox,
                        const Dem* dem = nullptr, const std::string& name = "box") {
  ImportOptions o;
  o.world_name = name;
  o.mesh_folder = name;
  o.selection.bbox = bbox;
  o.command_line = "test";
  return importOsmWorld(path, readOsm(path), o, dem);
}

// The plain XML read: nodes, ways and their tags, as osmium-tool writes them.
struct XmlOsm {
  struct Node {
    double lat, lon;
    std::map<std::string, std::string> tags;
  };
  struct Way {
    std::vector<std::int64_t> nodes;
    std::map<std::string, std::string> tags;
  };
  std::map<std::int64_t, Node> nodes;
  std::map<std::int64_t, Way> ways;
  std::map<std::int64_t, Way> relations;  // their way members as `nodes`
};

XmlOsm readXml(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  XmlOsm x;
  const std::regex element(R"(<(node|way|relation) ([^>]*?)(/?)>)");
  const std::regex attr(R"re((\w+)="([^"]*)")re");
  const std::regex tag(R"re(<tag k="([^"]*)" v="([^"]*)"/>)re");
  const std::regex nd(R"re(<nd ref="(-?\d+)"/>)re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string kind = (*it)[1], attrs = (*it)[2];
    std::map<std::string, std::string> a;
    for (auto at = std::sregex_iterator(attrs.begin(), attrs.end(), attr);
         at != std::sregex_iterator(); ++at) {
      a[(*at)[1]] = (*at)[2];
    }
    std::string body;
    if ((*it)[3] != "/") {
      const std::size_t start = it->position() + it->length();
      const std::size_t end = text.find("</" + kind + ">", start);
      body = text.substr(start, end - start);
    }
    std::map<std::string, std::string> tags;
    for (auto t = std::sregex_iterator(body.begin(), body.end(), tag); t != std::sregex_iterator();
         ++t) {
      tags[(*t)[1]] = (*t)[2];
    }
    const std::int64_t id = std::stoll(a["id"]);
    if (kind == "node") {
      x.nodes[id] = {std::stod(a["lat"]), std::stod(a["lon"]), tags};
    } else if (kind == "way") {
      XmlOsm::Way w{{}, tags};
      for (auto n = std::sregex_iterator(body.begin(), body.end(), nd); n != std::sregex_iterator();
           ++n) {
        w.nodes.push_back(std::stoll((*n)[1]));
      }
      x.ways[id] = w;
    } else {
      XmlOsm::Way r{{}, tags};
      const std::regex member(R"re(<member type="way" ref="(-?\d+)")re");
      for (auto m = std::sregex_iterator(body.begin(), body.end(), member);
           m != std::sregex_iterator(); ++m) {
        r.nodes.push_back(std::stoll((*m)[1]));
      }
      x.relations[id] = r;
    }
  }
  return x;
}

double geodesic(double lat1, double lon1, double lat2, double lon2) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);
  double s = 0;
  geod_inverse(&g, lat1, lon1, lat2, lon2, &s, nullptr, nullptr);
  return s;
}

// Schaan and Vaduz, with a stretch of the 220 kV line: towers, buildings, forest.
constexpr std::array<double, 4> kBox = {47.12, 9.485, 47.165, 9.53};

class OsmImportAgainstTheFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(tempDir("count"));
    const std::string cmd =
        "osmium extract --overwrite --strategy complete_ways -b " + std::to_string(kBox[1]) + "," +
        std::to_string(kBox[0]) + "," + std::to_string(kBox[3]) + "," + std::to_string(kBox[2]) +
        " " + kExtract + " -f osm -o " + (*dir_ / "box.osm").string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "osmium-tool (Debian osmium-tool) is needed: " << cmd;
    xml_ = new XmlOsm(readXml(*dir_ / "box.osm"));
    imported_ = new ImportedWorld(importBox(kExtract, kBox));
    world_ = new World(writeAndLoad(*imported_, *dir_, "box"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete world_;
    delete imported_;
    delete xml_;
    delete dir_;
  }
  static bool in(const XmlOsm::Node& n) {
    return n.lat >= kBox[0] && n.lat <= kBox[2] && n.lon >= kBox[1] && n.lon <= kBox[3];
  }
  static bool isLine(const XmlOsm::Way& w) {
    const auto p = w.tags.find("power");
    return p != w.tags.end() && (p->second == "line" || p->second == "minor_line");
  }
  static inline fs::path* dir_ = nullptr;
  static inline XmlOsm* xml_ = nullptr;
  static inline ImportedWorld* imported_ = nullptr;
  static inline World* world_ = nullptr;
};

TEST_F(OsmImportAgainstTheFile, TowersSpansAndBuildingsEqualAnIndependentCount) {
  std::set<std::int64_t> towers;
  int spans = 0, buildings = 0;
  for (const auto& [id, n] : xml_->nodes) {
    const auto p = n.tags.find("power");
    if (in(n) && p != n.tags.end() && (p->second == "tower" || p->second == "pole"))
      towers.insert(id);
  }
  for (const auto& [id, w] : xml_->ways) {
    if (isLine(w)) {
      for (std::size_t k = 0; k < w.nodes.size(); ++k) {
        if (in(xml_->nodes.at(w.nodes[k]))) towers.insert(w.nodes[k]);
        if (k + 1 < w.nodes.size() && in(xml_->nodes.at(w.nodes[k])) &&
            in(xml_->nodes.at(w.nodes[k + 1])))
          ++spans;
      }
    }
    const auto b = w.tags.find("building");
    if (b != w.tags.end() && b->second != "no") {
      bool all = true;
      for (const std::int64_t n : w.nodes) all = all && in(xml_->nodes.at(n));
      buildings += all;
    }
  }
  // Multipolygon buildings: every member way in the file and inside.
  for (const auto& [id, r] : xml_->relations) {
    const auto b = r.tags.find("building");
    const auto t = r.tags.find("type");
    if (b == r.tags.end() || b->second == "no" || t == r.tags.end() || t->second != "multipolygon")
      continue;
    bool all = !r.nodes.empty();
    for (const std::int64_t way : r.nodes) {
      all = all && xml_->ways.count(way) > 0;
      if (!all) break;
      for (const std::int64_t n : xml_->ways.at(way).nodes) all = all && in(xml_->nodes.at(n));
    }
    buildings += all;
  }
  int w_towers = 0, w_buildings = 0;
  std::set<std::string> w_spans;
  for (const WorldObject& o : world_->objects) {
    w_towers += o.object_class == ObjectClass::kTower;
    w_buildings += o.object_class == ObjectClass::kBuilding;
  }
  for (const PowerLine& l : world_->power_lines) {
    if (l.name.rfind("line_w", 0) == 0) w_spans.insert(l.name.substr(0, l.name.rfind("_p")));
  }
  EXPECT_GT(towers.size(), 10u);
  EXPECT_GT(buildings, 20);
  EXPECT_EQ(w_towers, static_cast<int>(towers.size()));
  EXPECT_EQ(static_cast<int>(w_spans.size()), spans);
  EXPECT_EQ(w_buildings, buildings);
  // Six cables of the 220 kV line: six phases a span, each under the line's circuit.
  int phases_1016 = 0;
  for (const PowerLine& l : world_->power_lines) {
    if (l.circuit == "line_w1016") {
      ++phases_1016;
      EXPECT_EQ(l.conductors, 2);  // wires=double
    }
  }
  int spans_1016 = 0;
  for (const std::string& s : w_spans) spans_1016 += s.rfind("line_w1016_", 0) == 0;
  EXPECT_EQ(phases_1016, 6 * spans_1016);
  ASSERT_TRUE(world_->geo);
  EXPECT_EQ(world_->geo->attribution, "\xC2\xA9 OpenStreetMap contributors");
}

TEST_F(OsmImportAgainstTheFile, SpansAreTheGeodesicDistanceAndTowersRoundTripToTheirNodes) {
  ASSERT_TRUE(world_->geo);
  const LocalFrame frame({world_->geo->lat_deg, world_->geo->lon_deg}, world_->geo->alt_m);
  EXPECT_EQ(frame.crs(), world_->geo->crs);
  std::map<std::int64_t, Eigen::Vector3d> tower_W;
  for (const WorldObject& o : world_->objects) {
    if (o.object_class != ObjectClass::kTower) continue;
    const std::int64_t id = std::stoll(o.name.substr(7));  // tower_n<ID>
    tower_W[id] = o.X_WO.translation();
    const XmlOsm::Node& n = xml_->nodes.at(id);
    const LatLon back = frame.toGeodetic(o.X_WO.translation().head<2>());
    EXPECT_LT(geodesic(back.lat_deg, back.lon_deg, n.lat, n.lon), 1e-3) << o.name;
  }
  int checked = 0;
  for (const auto& [id, w] : xml_->ways) {
    if (!isLine(w)) continue;
    for (std::size_t k = 0; k + 1 < w.nodes.size(); ++k) {
      if (!tower_W.count(w.nodes[k]) || !tower_W.count(w.nodes[k + 1])) continue;
      const XmlOsm::Node &a = xml_->nodes.at(w.nodes[k]), &b = xml_->nodes.at(w.nodes[k + 1]);
      const double truth = geodesic(a.lat, a.lon, b.lat, b.lon);
      const double span = (tower_W[w.nodes[k + 1]] - tower_W[w.nodes[k]]).head<2>().norm();
      EXPECT_NEAR(span, truth, 1e-3 * truth) << "way " << id << " span " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
}

TEST_F(OsmImportAgainstTheFile, FootprintAreasAreTheGeodesicAreas) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);
  int checked = 0;
  for (const WorldObject& o : world_->objects) {
    if (o.object_class != ObjectClass::kBuilding || o.name[9] != 'w') continue;
    const XmlOsm::Way& w = xml_->ways.at(std::stoll(o.name.substr(10)));
    std::vector<double> lats, lons;
    for (std::size_t k = 0; k + 1 < w.nodes.size(); ++k) {
      lats.push_back(xml_->nodes.at(w.nodes[k]).lat);
      lons.push_back(xml_->nodes.at(w.nodes[k]).lon);
    }
    double area = 0.0;
    geod_polygonarea(&g, lats.data(), lons.data(), static_cast<int>(lats.size()), &area, nullptr);
    // The mesh's roof: its upward faces at its top.
    const TriangleMesh& m = *std::get<MeshShape>(o.shape).mesh;
    const double top = m.bounds().max().z();
    double roof = 0.0;
    for (const Eigen::Vector3i& t : m.triangles) {
      const Eigen::Vector3d &a = m.vertices_m[t.x()], &b = m.vertices_m[t.y()],
                            &c = m.vertices_m[t.z()];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.z() > 0 && a.z() == top && b.z() == top && c.z() == top) roof += 0.5 * n.z();
    }
    EXPECT_NEAR(roof, std::abs(area), 5e-3 * std::abs(area)) << o.name;
    EXPECT_TRUE(isClosedMesh(m)) << o.name;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// Hostile inputs: each refused with the element's id.
std::string writeOsm(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path p = dir / name;
  std::ofstream(p)
      << "<?xml version='1.0' encoding='UTF-8'?>\n<osm version=\"0.6\" generator=\"test\">\n"
      << body << "</osm>\n";
  return p.string();
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

const char* kSquare =
    "<node id=\"1\" lat=\"47.1000\" lon=\"9.5000\"/>\n<node id=\"2\" lat=\"47.1000\" "
    "lon=\"9.5002\"/>\n"
    "<node id=\"3\" lat=\"47.1002\" lon=\"9.5002\"/>\n<node id=\"4\" lat=\"47.1002\" "
    "lon=\"9.5000\"/>\n";

TEST(OsmImportHostile, EachBadInputNamesItsElement) {
  const fs::path dir = tempDir("hostile");
  const std::array<double, 4> box = {47.0, 9.4, 47.2, 9.6};
  // A way whose nodes the file lacks.
  const std::string missing = writeOsm(
      dir, "missing.osm",
      std::string(kSquare) +
          "<way id=\"7\"><nd ref=\"1\"/><nd ref=\"99\"/><tag k=\"power\" v=\"line\"/></way>\n");
  std::string e = errorOf([&] { readOsm(missing); });
  EXPECT_NE(e.find("way 7 references node 99"), std::string::npos) << e;
  // A self-intersecting footprint (a bow tie).
  const std::string bowtie = writeOsm(dir, "bowtie.osm",
                                      std::string(kSquare) +
                                          "<way id=\"10\"><nd ref=\"1\"/><nd ref=\"2\"/><nd "
                                          "ref=\"4\"/><nd ref=\"3\"/><nd ref=\"1\"/>"
                                          "<tag k=\"building\" v=\"yes\"/></way>\n");
  e = errorOf([&] { importBox(bowtie, box); });
  EXPECT_NE(e.find("way 10"), std::string::npos) << e;
  EXPECT_NE(e.find("ntersect"), std::string::npos) << e;
  // An absurd height.
  const std::string tall =
      writeOsm(dir, "tall.osm",
               std::string(kSquare) +
                   "<way id=\"11\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/><nd "
                   "ref=\"1\"/>"
                   "<tag k=\"building\" v=\"yes\"/><tag k=\"height\" v=\"1e9\"/></way>\n");
  e = errorOf([&] { importBox(tall, box); });
  EXPECT_NE(e.find("way 11: height=1e9"), std::string::npos) << e;
  // Towers at the antimeridian and at a pole.
  const std::string date_line = writeOsm(
      dir, "antimeridian.osm",
      "<node id=\"5\" lat=\"10.0\" lon=\"180.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<node id=\"6\" lat=\"10.001\" lon=\"179.999\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<way id=\"12\"><nd ref=\"6\"/><nd ref=\"5\"/><tag k=\"power\" v=\"line\"/></way>\n");
  e = errorOf([&] { importBox(date_line, {9.9, 179.9, 10.1, 180.0}); });
  EXPECT_NE(e.find("node 5"), std::string::npos) << e;
  EXPECT_NE(e.find("antimeridian"), std::string::npos) << e;
  ImportOptions along;
  along.world_name = along.mesh_folder = "a";
  along.selection.along_way = 12;
  e = errorOf([&] { importOsmWorld(date_line, readOsm(date_line), along, nullptr); });
  EXPECT_NE(e.find("node 5"), std::string::npos) << e;
  const std::string pole = writeOsm(
      dir, "pole.osm",
      "<node id=\"8\" lat=\"89.99\" lon=\"10.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<node id=\"9\" lat=\"89.98\" lon=\"10.0\"><tag k=\"power\" v=\"tower\"/></node>\n"
      "<way id=\"13\"><nd ref=\"9\"/><nd ref=\"8\"/><tag k=\"power\" v=\"line\"/></way>\n");
  e = errorOf([&] { importBox(pole, {84.0, 9.0, 85.0, 11.0}); });
  EXPECT_NE(e.find("pole"), std::string::npos) << e;
  ImportOptions at_pole;
  at_pole.world_name = at_pole.mesh_folder = "p";
  at_pole.selection.along_way = 13;
  e = errorOf([&] { importOsmWorld(pole, readOsm(pole), at_pole, nullptr); });
  EXPECT_NE(e.find("tower node 9 lies at latitude 89.98"), std::string::npos) << e;
  EXPECT_NE(e.find("pole"), std::string::npos) << e;
  // A box half the globe across, whose corners the local frame cannot reach: said so, with no
  // "inf km".
  const std::string square = writeOsm(dir, "square.osm", kSquare);
  e = errorOf([&] { importBox(square, {0.0, 0.0, 80.0, 170.0}); });
  EXPECT_NE(e.find("the selection is beyond the local frame"), std::string::npos) << e;
  // A truncated .pbf: the last element read is named.
  const fs::path cut = dir / "cut.osm.pbf";
  {
    std::ifstream in(kExtract, std::ios::binary);
    std::string bytes(300000, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  e = errorOf([&] { readOsm(cut.string()); });
  EXPECT_NE(e.find("breaks off after"), std::string::npos) << e;
  // Through the command (exit 2, nothing written): tests/apps/import_osm_cli_test.cc.
  fs::remove_all(dir);
}

// Terrain: a GeoTIFF made here (a plane in latitude and longitude, so bilinear interpolation is
// exact) lifts every tower and building onto it, and the terrain is a closed solid.
TEST(OsmImportDem, TowersAndBuildingsStandOnTheTerrain) {
  const fs::path dir = tempDir("dem");
  const std::string tif = (dir / "dem.tif").string();
  const double lon0 = 9.48, lat0 = 47.17, d = 0.0005;  // 0.0005 deg pixels, 120 x 120
  const auto height = [&](double lat, double lon) {
    return 450.0 + 2000.0 * (lat - lat0) + 1500.0 * (lon - lon0);
  };
  {
    GDALAllRegister();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    ASSERT_NE(gtiff, nullptr);
    std::unique_ptr<GDALDataset> ds(gtiff->Create(tif.c_str(), 120, 120, 1, GDT_Float32, nullptr));
    double gt[6] = {lon0, d, 0, lat0, 0, -d};
    ds->SetGeoTransform(gt);
    OGRSpatialReference wgs;
    wgs.SetWellKnownGeogCS("WGS84");
    ds->SetSpatialRef(&wgs);
    std::vector<float> z(120 * 120);
    for (int j = 0; j < 120; ++j) {
      for (int i = 0; i < 120; ++i)
        z[j * 120 + i] = static_cast<float>(height(lat0 - (j + 0.5) * d, lon0 + (i + 0.5) * d));
    }
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 120, 120, z.data(), 120, 120,
                                             GDT_Float32, 0, 0),
              CE_None);
  }
  const Dem dem(tif);
  EXPECT_NEAR(*dem.height_m({47.16, 9.49}), height(47.16, 9.49), 1e-3);
  const std::array<double, 4> box = {47.14, 9.49, 47.165, 9.52};
  const World w = writeAndLoad(importBox(kExtract, box, &dem, "dem"), dir, "dem");
  ASSERT_TRUE(w.geo);
  EXPECT_FALSE(w.ground_height_m);
  const LocalFrame frame({w.geo->lat_deg, w.geo->lon_deg}, w.geo->alt_m);
  int towers = 0;
  bool terrain = false;
  for (const WorldObject& o : w.objects) {
    const Eigen::Vector3d p = o.X_WO.translation();
    const LatLon q = frame.toGeodetic(p.head<2>());
    if (o.object_class == ObjectClass::kTower) {
      EXPECT_NEAR(p.z() + w.geo->alt_m, height(q.lat_deg, q.lon_deg), 0.01) << o.name;
      ++towers;
    }
    if (o.name == "terrain") {
      terrain = true;
      EXPECT_TRUE(isClosedMesh(*std::get<MeshShape>(o.shape).mesh));
    }
  }
  EXPECT_TRUE(terrain);
  EXPECT_GT(towers, 3);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace uavsim::sim::geo
