#include "sim/geo/osm_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "sim/geo/footprint.h"
#include "sim/geo/line_design.h"
#include "sim/scenario/catenary.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim::geo {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Chosen, not measured (docs/osm.md "Defaults").
constexpr double kMaxAbsLatitude_deg = 85.0;  // beyond it the frame's east and north degrade
constexpr double kMaxExtent_m = 200e3;        // transverse Mercator scale error below 5e-4
constexpr double kStoreyHeight_m = 3.0;       // building:levels x this
constexpr double kMaxBuildingHeight_m = 1000.0;
constexpr double kMaxTowerHeight_m = 300.0;
constexpr double kMaxTreeHeight_m = 150.0;
constexpr double kMaxLevels = 200.0;
constexpr double kLoneTreeHeight_m = 12.0;  // natural=tree without height
constexpr double kForestCell_m = 10.0;      // one tree per cell of this side: 100 trees / ha
constexpr double kForestTreeMin_m = 15.0, kForestTreeMax_m = 25.0;
constexpr double kTreeMeshHeight_m = 10.0;   // tree.obj; scaled to each tree's height
constexpr double kAerialwayHeight_m = 10.0;  // the rope above the ground at its supports
constexpr double kAerialwayCatenary_m = 800.0;
constexpr double kAerialwayClearance_m = 3.0;
constexpr double kAerialwayRadius_m = 0.025;
constexpr double kHeadroom_m = 30.0;  // bounds above the highest geometry
constexpr double kTerrainMinStep_m = 2.0;
constexpr double kTerrainSkirt_m = 2.0;  // the terrain solid's bottom below its lowest point
constexpr std::int64_t kMaxObjects = 100000;
constexpr double kMaxCapsuleLength_m = 1.0;  // as the world loader cuts conductors

// Default heights by building type (chosen).
double defaultBuildingHeight_m(const std::string& type) {
  static const std::map<std::string, double> heights = {
      {"house", 7.0},
      {"detached", 7.0},
      {"semidetached_house", 7.0},
      {"terrace", 7.0},
      {"bungalow", 4.0},
      {"residential", 12.0},
      {"apartments", 15.0},
      {"commercial", 10.0},
      {"retail", 8.0},
      {"office", 15.0},
      {"industrial", 10.0},
      {"warehouse", 10.0},
      {"garage", 3.0},
      {"garages", 3.0},
      {"carport", 3.0},
      {"shed", 3.0},
      {"hut", 3.0},
      {"roof", 4.0},
      {"barn", 8.0},
      {"farm_auxiliary", 7.0},
      {"stable", 6.0},
      {"farm", 8.0},
      {"church", 20.0},
      {"chapel", 8.0},
      {"school", 12.0},
      {"hospital", 20.0},
      {"hotel", 15.0},
      {"public", 12.0},
      {"civic", 12.0},
      {"train_station", 10.0},
      {"transformer_tower", 8.0},
      {"greenhouse", 4.0},
      {"service", 4.0},
  };
  const auto it = heights.find(type);
  return it != heights.end() ? it->second : 8.0;  // building=yes and anything else
}

std::string num(double v, int decimals = 4) {
  if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  // Trailing zeros off: "12.5000" -> "12.5", "3.0000" -> "3".
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}
std::string vec(const Eigen::Vector3d& v) {
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
}
// A YAML double-quoted scalar (the JSON escapes are YAML's).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char e[8];
      std::snprintf(e, sizeof e, "\\x%02x", static_cast<unsigned char>(c));
      out += e;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// The largest of a `;`-separated list of numbers (voltage=220000;110000), 0 when none parses.
double largestValue(const std::string& text) {
  double best = 0.0;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ';');) {
    double v = 0.0;
    if (parseMetres(part, v)) best = std::max(best, v);
  }
  return best;
}
// The sum of a `;`-separated list of integers (cables=6;3), 0 when none parses.
int sumOfCounts(const std::string& text) {
  int total = 0;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ';');) {
    double v = 0.0;
    if (parseMetres(part, v) && v >= 1.0 && v == std::floor(v) && v <= 64.0)
      total += static_cast<int>(v);
  }
  return total;
}

std::string tagOr(const std::map<std::string, std::string>& tags, const std::string& key,
                  const std::string& fallback = "") {
  const auto it = tags.find(key);
  return it != tags.end() ? it->second : fallback;
}

// A mesh built from boxes and frusta (towers, the tree).
class SolidBuilder {
 public:
  // A frustum with square sections: half-width w0 at z0, w1 at z1, centred on (cx, cy).
  void frustum(double cx, double cy, double z0, double w0x, double w0y, double z1, double w1x,
               double w1y) {
    const int base = static_cast<int>(mesh.vertices_m.size());
    const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k)
      mesh.vertices_m.emplace_back(cx + sx[k] * w0x, cy + sy[k] * w0y, z0);
    for (int k = 0; k < 4; ++k)
      mesh.vertices_m.emplace_back(cx + sx[k] * w1x, cy + sy[k] * w1y, z1);
    const auto quad = [&](int a, int b, int c, int d) {
      mesh.triangles.emplace_back(base + a, base + b, base + c);
      mesh.triangles.emplace_back(base + a, base + c, base + d);
    };
    quad(0, 3, 2, 1);  // bottom, facing down
    quad(4, 5, 6, 7);  // top
    for (int k = 0; k < 4; ++k) quad(k, (k + 1) % 4, 4 + (k + 1) % 4, 4 + k);
  }
  void box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const Eigen::Vector3d c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    frustum(c.x(), c.y(), lo.z(), h.x(), h.y(), hi.z(), h.x(), h.y());
  }
  // A cone (n sides) from radius r at z0 to a point at z1.
  void cone(double r, double z0, double z1, int n) {
    const int base = static_cast<int>(mesh.vertices_m.size());
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * std::numbers::pi * k / n;
      mesh.vertices_m.emplace_back(r * std::cos(a), r * std::sin(a), z0);
    }
    mesh.vertices_m.emplace_back(0.0, 0.0, z1);
    mesh.vertices_m.emplace_back(0.0, 0.0, z0);
    for (int k = 0; k < n; ++k) {
      mesh.triangles.emplace_back(base + k, base + (k + 1) % n, base + n);
      mesh.triangles.emplace_back(base + (k + 1) % n, base + k, base + n + 1);
    }
  }
  TriangleMesh mesh;
};

// The tower: a tapering square lattice body (as a solid), a cross-arm each side at each level,
// and a peak (the earth wire's place, without the wire).
TriangleMesh towerMesh(const TowerDesign& d) {
  SolidBuilder b;
  const VoltageClass& c = *d.vclass;
  const double top_arm_m = *std::max_element(d.arm_heights_m.begin(), d.arm_heights_m.end());
  const double body_top_m = top_arm_m + 0.5;
  const auto halfWidth = [&](double z) {
    return c.body_base_half_width_m + (c.body_top_half_width_m - c.body_base_half_width_m) *
                                          std::clamp(z / body_top_m, 0.0, 1.0);
  };
  b.frustum(0, 0, 0.0, halfWidth(0.0), halfWidth(0.0), body_top_m, halfWidth(body_top_m),
            halfWidth(body_top_m));
  // The peak above the body, to the tower's height.
  const double w = c.body_top_half_width_m;
  b.frustum(0, 0, body_top_m, w, w, d.height_m, 0.15 * w + 0.05, 0.15 * w + 0.05);
  // Arms across the line (local y), from the body's face outwards, 0.25 x spacing deep.
  const double arm_half_depth = std::max(0.1, 0.08 * c.phase_spacing_m);
  for (std::size_t k = 0; k < d.arm_heights_m.size(); ++k) {
    const double z = d.arm_heights_m[k];
    const double body = halfWidth(z + arm_half_depth);
    if (d.arm_reach_m[k] <= body) continue;
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector3d lo(-arm_half_depth, side > 0 ? body : -d.arm_reach_m[k],
                               z - arm_half_depth);
      const Eigen::Vector3d hi(arm_half_depth, side > 0 ? d.arm_reach_m[k] : -body,
                               z + arm_half_depth);
      b.box(lo, hi);
    }
  }
  return b.mesh;
}

TriangleMesh treeMesh() {
  SolidBuilder b;
  const double h = kTreeMeshHeight_m;
  b.box({-0.15, -0.15, 0.0}, {0.15, 0.15, 0.3 * h});  // trunk
  b.cone(0.3 * h, 0.3 * h, h, 8);                     // crown
  return b.mesh;
}

// A closed block under the DEM's surface: the heightfield on top, walls down to `bottom_m`, a
// flat bottom.
TriangleMesh terrainMesh(const std::vector<double>& z, int nx, int ny, double x0, double y0,
                         double step, double bottom_m) {
  TriangleMesh m;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i)
      m.vertices_m.emplace_back(x0 + i * step, y0 + j * step, z[j * nx + i]);
  }
  const auto top = [&](int i, int j) { return j * nx + i; };
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      m.triangles.emplace_back(top(i, j), top(i + 1, j), top(i + 1, j + 1));
      m.triangles.emplace_back(top(i, j), top(i + 1, j + 1), top(i, j + 1));
    }
  }
  // The boundary, counter-clockwise seen from above, and below each of its points the bottom.
  std::vector<int> ring;
  for (int i = 0; i + 1 < nx; ++i) ring.push_back(top(i, 0));
  for (int j = 0; j + 1 < ny; ++j) ring.push_back(top(nx - 1, j));
  for (int i = nx - 1; i > 0; --i) ring.push_back(top(i, ny - 1));
  for (int j = ny - 1; j > 0; --j) ring.push_back(top(0, j));
  const int first_bottom = static_cast<int>(m.vertices_m.size());
  for (const int v : ring) {
    Eigen::Vector3d p = m.vertices_m[v];
    p.z() = bottom_m;
    m.vertices_m.push_back(p);
  }
  const int n = static_cast<int>(ring.size());
  for (int k = 0; k < n; ++k) {
    const int a = ring[k], b = ring[(k + 1) % n];
    const int a0 = first_bottom + k, b0 = first_bottom + (k + 1) % n;
    m.triangles.emplace_back(a0, b0, b);
    m.triangles.emplace_back(a0, b, a);
  }
  // The bottom: a fan from its centre (no triangle degenerate), facing down.
  m.vertices_m.emplace_back(x0 + 0.5 * (nx - 1) * step, y0 + 0.5 * (ny - 1) * step, bottom_m);
  const int centre = static_cast<int>(m.vertices_m.size()) - 1;
  for (int k = 0; k < n; ++k) {
    m.triangles.emplace_back(centre, first_bottom + (k + 1) % n, first_bottom + k);
  }
  return m;
}

// Seeded uniform numbers for one forest cell, the same whatever else the import takes:
// SplitMix64 (Steele, Lea and Flood 2014) over the seed, the area and the cell.
class CellStream {
 public:
  CellStream(std::uint64_t seed, std::int64_t area_key, std::int64_t i, std::int64_t j)
      : state_(mix(mix(mix(seed) ^ static_cast<std::uint64_t>(area_key)) ^
                   static_cast<std::uint64_t>(i)) ^
               static_cast<std::uint64_t>(j)) {}
  double uniform() {
    return static_cast<double>(mix(state_ += 0x9e3779b97f4a7c15ULL) >> 11) * 0x1.0p-53;
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

class Importer {
 public:
  Importer(const std::string& path, const OsmExtract& x, const ImportOptions& o, const Dem* dem)
      : path_(path), x_(x), o_(o), dem_(dem) {}

  ImportedWorld run();

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw LoadError(path_, 0, 0, message);
  }

  void checkNode(std::int64_t id, LatLon p, const char* what) const {
    std::ostringstream m;
    m.precision(10);
    if (!(std::abs(p.lat_deg) <= kMaxAbsLatitude_deg)) {
      m << what << " node " << id << " lies at latitude " << p.lat_deg << ", within "
        << 90.0 - kMaxAbsLatitude_deg
        << " degrees of a pole: the local frame (a transverse Mercator at the origin) takes "
           "latitudes in [-"
        << kMaxAbsLatitude_deg << ", " << kMaxAbsLatitude_deg << "] (docs/osm.md, \"Limits\")";
      fail(m.str());
    }
    if (!(std::abs(p.lon_deg) < 180.0)) {
      m << what << " node " << id << " lies on the antimeridian (longitude " << p.lon_deg
        << "): a selection must keep to one side of it (docs/osm.md, \"Limits\")";
      fail(m.str());
    }
  }

  Eigen::Vector2d local(LatLon p) const { return frame_->toLocal(p); }

  bool inside(LatLon p) const {
    if (o_.selection.bbox) {
      const auto& b = *o_.selection.bbox;
      return p.lat_deg >= b[0] && p.lat_deg <= b[2] && p.lon_deg >= b[1] && p.lon_deg <= b[3];
    }
    if (std::abs(p.lat_deg - frame_->origin().lat_deg) > 5.0 ||
        std::abs(p.lon_deg - frame_->origin().lon_deg) > 10.0) {
      return false;  // far beyond any buffer: not worth projecting
    }
    return insideLocal(local(p));
  }
  bool insideLocal(const Eigen::Vector2d& q) const {
    if (o_.selection.bbox) return inside(frame_->toGeodetic(q));
    for (std::size_t k = 0; k + 1 < along_xy_.size(); ++k) {
      const Eigen::Vector2d a = along_xy_[k], ab = along_xy_[k + 1] - a;
      const double t =
          ab.squaredNorm() > 0 ? std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      if ((a + t * ab - q).norm() <= o_.selection.buffer_m) return true;
    }
    return along_xy_.size() == 1 && (along_xy_[0] - q).norm() <= o_.selection.buffer_m;
  }

  double ground_m(const Eigen::Vector2d& xy, const std::string& what) const {
    if (!dem_) return 0.0;
    const LatLon p = frame_->toGeodetic(xy);
    const std::optional<double> h = dem_->height_m(p);
    if (!h) {
      std::ostringstream m;
      m.precision(9);
      m << "the DEM '" << dem_->path() << "' has no height at lat " << p.lat_deg << ", lon "
        << p.lon_deg << " (outside it or nodata), needed for " << what;
      throw LoadError(dem_->path(), 0, 0, m.str());
    }
    return *h - alt_m_;
  }

  void resolveSelection();
  void takeTowersAndSpans();
  void takeBuildings();
  void takeTrees();
  void takeAerialways();
  void buildTerrain();
  std::string yaml() const;
  void checkLimits() const;

  // The tower's direction along way `w` at node index k: the bisector of its spans.
  Eigen::Vector2d alongAt(const OsmWay& w, std::size_t k) const {
    const auto dir = [&](std::size_t a, std::size_t b) -> Eigen::Vector2d {
      const Eigen::Vector2d d = local(w.points[b]) - local(w.points[a]);
      return d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
    };
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    if (k > 0) sum += dir(k - 1, k);
    if (k + 1 < w.points.size()) sum += dir(k, k + 1);
    if (sum.norm() < 1e-9) sum = k > 0 ? dir(k - 1, k) : Eigen::Vector2d::UnitX();
    return sum.norm() > 1e-9 ? Eigen::Vector2d(sum.normalized()) : Eigen::Vector2d::UnitX();
  }

  struct LineInfo {
    const VoltageClass* vclass = nullptr;
    int cables = 3;
    int bundle = 1;
  };
  LineInfo lineInfo(const OsmWay& w) const {
    LineInfo info;
    double voltage = largestValue(tagOr(w.tags, "voltage"));
    if (voltage <= 0.0) voltage = tagOr(w.tags, "power") == "minor_line" ? 400.0 : 110000.0;
    info.vclass = &voltageClass(voltage);
    const int cables = sumOfCounts(tagOr(w.tags, "cables"));
    info.cables = cables > 0 ? cables : 3;
    const std::string wires = tagOr(w.tags, "wires");
    const int bundle = wires.empty() ? 1 : bundleCount(wires.substr(0, wires.find(';')));
    info.bundle = bundle > 0 ? bundle : 1;
    return info;
  }

  double towerHeightTag(const OsmNode* n, const VoltageClass& c, int cables) const {
    if (n == nullptr || n->height.empty()) return 0.0;
    double h = 0.0;
    if (!parseMetres(n->height, h) || !(h > 0.0 && h <= kMaxTowerHeight_m)) {
      fail("node " + std::to_string(n->id) + ": height=" + n->height +
           " is not a tower height in (0, " + num(kMaxTowerHeight_m) + "] metres");
    }
    const double room = minTowerHeight_m(c, cables) - c.lowest_attachment_m + 2.0;
    if (h < room) {
      fail("node " + std::to_string(n->id) + ": height=" + n->height + " leaves no room for the " +
           std::to_string(cables) + " cables of a " + c.name + " line (at least " + num(room) +
           " m: docs/osm.md, \"Towers and conductors\")");
    }
    return h;
  }

  const std::string& path_;
  const OsmExtract& x_;
  const ImportOptions& o_;
  const Dem* dem_;
  std::unique_ptr<LocalFrame> frame_;
  double alt_m_ = 0.0;
  const OsmWay* along_ = nullptr;
  std::vector<Eigen::Vector2d> along_xy_;
  Eigen::AlignedBox2d region_xy_;
  double top_m_ = 0.0;
  double ground_min_m_ = 0.0;

  std::vector<std::string> objects_;  // YAML lines of `objects`
  std::vector<std::string> lines_;    // YAML lines of `power_lines`
  std::map<std::string, std::string> meshes_;
  ImportedWorld out_;
  std::optional<std::string> terrain_line_;
};

void Importer::resolveSelection() {
  const Selection& s = o_.selection;
  LatLon origin;
  if (s.bbox) {
    const auto& b = *s.bbox;
    if (!(std::abs(b[0]) <= kMaxAbsLatitude_deg && std::abs(b[2]) <= kMaxAbsLatitude_deg)) {
      fail("--bbox reaches within " + num(90.0 - kMaxAbsLatitude_deg) + " degrees of a pole: the " +
           "local frame takes latitudes in [-" + num(kMaxAbsLatitude_deg) + ", " +
           num(kMaxAbsLatitude_deg) + "] (docs/osm.md, \"Limits\")");
    }
    origin = {0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3])};
  } else {
    for (const OsmWay& w : x_.power_lines) {
      if (w.id == *s.along_way) along_ = &w;
    }
    if (!along_) {
      fail("--along " + std::to_string(*s.along_way) +
           ": the file has no power line (power=line | minor_line) way of that id");
    }
    const int n = static_cast<int>(along_->points.size());
    const int from = s.from_tower.value_or(0), to = s.to_tower.value_or(n - 1);
    if (from < 0 || to >= n || from >= to) {
      fail("--from-tower " + std::to_string(from) + " --to-tower " + std::to_string(to) + ": way " +
           std::to_string(along_->id) + " has towers 0 to " + std::to_string(n - 1) +
           " (0-based node indices); expected 0 <= from < to <= " + std::to_string(n - 1));
    }
    double lat_lo = 90, lat_hi = -90, lon_lo = 180, lon_hi = -180;
    for (int k = from; k <= to; ++k) {
      const LatLon p = along_->points[k];
      checkNode(along_->node_ids[k], p, "tower");
      if (k > from && std::abs(p.lon_deg - along_->points[k - 1].lon_deg) > 180.0) {
        fail("way " + std::to_string(along_->id) + " crosses the antimeridian between nodes " +
             std::to_string(along_->node_ids[k - 1]) + " and " +
             std::to_string(along_->node_ids[k]));
      }
      lat_lo = std::min(lat_lo, p.lat_deg);
      lat_hi = std::max(lat_hi, p.lat_deg);
      lon_lo = std::min(lon_lo, p.lon_deg);
      lon_hi = std::max(lon_hi, p.lon_deg);
    }
    origin = {0.5 * (lat_lo + lat_hi), 0.5 * (lon_lo + lon_hi)};
  }
  // Round the origin to 1e-6 degrees (0.1 m) so the world records a short, exact number.
  origin.lat_deg = std::round(origin.lat_deg * 1e6) / 1e6;
  origin.lon_deg = std::round(origin.lon_deg * 1e6) / 1e6;
  frame_ = std::make_unique<LocalFrame>(origin, 0.0);
  if (s.bbox) {
    const auto& b = *s.bbox;
    for (int k = 0; k <= 16; ++k) {  // the bbox's edges, projected
      const double f = k / 16.0;
      for (const LatLon p :
           {LatLon{b[0], b[1] + f * (b[3] - b[1])}, LatLon{b[2], b[1] + f * (b[3] - b[1])},
            LatLon{b[0] + f * (b[2] - b[0]), b[1]}, LatLon{b[0] + f * (b[2] - b[0]), b[3]}}) {
        region_xy_.extend(local(p));
      }
    }
  } else {
    const int from = s.from_tower.value_or(0);
    const int to = s.to_tower.value_or(static_cast<int>(along_->points.size()) - 1);
    for (int k = from; k <= to; ++k) along_xy_.push_back(local(along_->points[k]));
    for (const Eigen::Vector2d& p : along_xy_) {
      region_xy_.extend(p - Eigen::Vector2d::Constant(s.buffer_m));
      region_xy_.extend(p + Eigen::Vector2d::Constant(s.buffer_m));
    }
  }
  const double extent = region_xy_.sizes().maxCoeff();
  if (!(extent <= kMaxExtent_m) && !o_.load.allow_large) {
    // A selection a good part of the globe across has points the local projection cannot reach.
    const std::string across =
        std::isfinite(extent) ? num(extent / 1000.0, 1) + " km across" : "beyond the local frame";
    fail("the selection is " + across + "; the local frame keeps " +
         "distances exact to 5e-4 within " + num(kMaxExtent_m / 1000.0, 0) +
         " km (docs/osm.md, \"Limits\"; --allow-large lifts this)");
  }
}

void Importer::takeTowersAndSpans() {
  // Every node of a power line is a support, tagged or not; a tower belongs to the first line
  // that passes it (the --along line first), which orients it and sizes it.
  std::vector<const OsmWay*> ways;
  if (along_) ways.push_back(along_);
  for (const OsmWay& w : x_.power_lines) {
    if (&w != along_) ways.push_back(&w);
  }
  struct Support {
    const OsmWay* way = nullptr;
    std::size_t index = 0;
  };
  std::map<std::int64_t, Support> supports;
  const auto inRange = [&](const OsmWay* w, std::size_t k) {
    if (w != along_) return true;
    const int from = o_.selection.from_tower.value_or(0);
    const int to = o_.selection.to_tower.value_or(static_cast<int>(w->points.size()) - 1);
    return static_cast<int>(k) >= from && static_cast<int>(k) <= to;
  };
  // Nodes of the --along line outside --from/--to-tower stay out (unless the line passes them
  // again inside the range).
  std::set<std::int64_t> excluded, allowed;
  if (along_) {
    for (std::size_t k = 0; k < along_->points.size(); ++k) {
      (inRange(along_, k) ? allowed : excluded).insert(along_->node_ids[k]);
    }
  }
  for (const OsmWay* w : ways) {
    for (std::size_t k = 0; k < w->points.size(); ++k)
      supports.emplace(w->node_ids[k], Support{w, k});
  }
  std::map<std::int64_t, LatLon> taken;  // tower id -> position
  const auto takeTower = [&](std::int64_t id, LatLon p) {
    if (excluded.count(id) > 0 && allowed.count(id) == 0) return;
    if (!inside(p)) return;
    checkNode(id, p, "tower");
    taken.emplace(id, p);
  };
  for (const auto& [id, s] : supports) takeTower(id, s.way->points[s.index]);
  for (const auto& [id, n] : x_.towers) {
    if (supports.count(id) == 0) takeTower(id, n.p);
  }

  std::map<std::string, std::string> tower_mesh_files;
  for (const auto& [id, p] : taken) {
    const auto sit = supports.find(id);
    const auto nit = x_.towers.find(id);
    const OsmNode* node = nit != x_.towers.end() ? &nit->second : nullptr;
    LineInfo info;
    info.vclass = &voltageClass(110000.0);
    Eigen::Vector2d along = Eigen::Vector2d::UnitX();
    if (sit != supports.end()) {
      info = lineInfo(*sit->second.way);
      along = alongAt(*sit->second.way, sit->second.index);
    }
    const double tagged = towerHeightTag(node, *info.vclass, info.cables);
    const TowerDesign design = towerDesign(*info.vclass, info.cables, tagged);
    const std::string mesh = std::string("tower_") + info.vclass->name + "_" +
                             std::to_string(info.cables) + "c_" + num(design.height_m, 1) + "m.obj";
    std::string file = mesh;
    std::replace(file.begin(), file.end(), ' ', '_');
    if (meshes_.count(file) == 0) {
      meshes_[file] =
          objText(towerMesh(design), std::string("lattice tower, ") + info.vclass->name + ", " +
                                         std::to_string(info.cables) + " cables, " +
                                         num(design.height_m, 1) + " m (docs/osm.md)");
    }
    const Eigen::Vector2d xy = local(p);
    const double z = ground_m(xy, "tower node " + std::to_string(id));
    top_m_ = std::max(top_m_, z + design.height_m);
    const double yaw_deg = std::atan2(along.y(), along.x()) * kRadToDeg;
    objects_.push_back("    - {name: tower_n" + std::to_string(id) + ", class: tower, mesh: " +
                       o_.mesh_folder + "/" + file + ", position: " + vec({xy.x(), xy.y(), z}) +
                       ", rpy_deg: [0, 0, " + num(yaw_deg, 3) + "]}");
    ++out_.towers;
  }

  // Spans: consecutive towers of a line, both taken; each phase one power_lines entry.
  for (const OsmWay* w : ways) {
    const LineInfo info = lineInfo(*w);
    bool any = false;
    for (std::size_t k = 0; k + 1 < w->points.size(); ++k) {
      if (taken.count(w->node_ids[k]) == 0 || taken.count(w->node_ids[k + 1]) == 0) continue;
      if (w == along_ && !(inRange(w, k) && inRange(w, k + 1))) continue;
      if (w->node_ids[k] == w->node_ids[k + 1]) continue;
      any = true;
      ++out_.spans;
      std::array<Eigen::Vector3d, 2> base;
      std::array<Eigen::Vector2d, 2> across;
      std::array<TowerDesign, 2> design;
      for (int e = 0; e < 2; ++e) {
        const std::int64_t id = w->node_ids[k + e];
        const Eigen::Vector2d xy = local(w->points[k + e]);
        base[e] = {xy.x(), xy.y(), ground_m(xy, "tower node " + std::to_string(id))};
        const Eigen::Vector2d a = alongAt(*w, k + e);
        across[e] = {-a.y(), a.x()};
        const auto nit = x_.towers.find(id);
        const OsmNode* node = nit != x_.towers.end() ? &nit->second : nullptr;
        // The tower's own design when it belongs to this line, else this line's at its height.
        design[e] =
            towerDesign(*info.vclass, info.cables, towerHeightTag(node, *info.vclass, info.cables));
      }
      const VoltageClass& c = *info.vclass;
      const double span_m = (base[1] - base[0]).head<2>().norm();
      for (std::size_t p = 0; p < design[0].phases.size(); ++p) {
        Eigen::Vector3d a, b;
        a << base[0].head<2>() + design[0].phases[p].lateral_m * across[0],
            base[0].z() + design[0].phases[p].height_m;
        b << base[1].head<2>() + design[1].phases[p].lateral_m * across[1],
            base[1].z() + design[1].phases[p].height_m;
        // The sag of a level span with the class's catenary parameter, less where the ground
        // clearance needs it: the chord minus the ground at nine points along the span bounds
        // the parabola's 4 sag s (1 - s).
        double sag =
            c.catenary_parameter_m * (std::cosh(span_m / (2.0 * c.catenary_parameter_m)) - 1.0);
        for (int q = 1; q <= 9; ++q) {
          const double s = q / 10.0;
          const Eigen::Vector3d chord = a + s * (b - a);
          const double g =
              dem_ ? ground_m(chord.head<2>(), "the ground under span " + std::to_string(k) +
                                                   " of way " + std::to_string(w->id))
                   : 0.0;
          sag = std::min(sag, (chord.z() - g - c.min_ground_clearance_m) / (4.0 * s * (1.0 - s)));
        }
        sag = std::max(sag, 0.0);
        const double spacing = info.bundle > 1 ? kBundleSpacing_m : 0.0;
        if (span_m > 0.0) {
          out_.capsules += Catenary(a, b, sag).segmentCount(kMaxCapsuleLength_m) * info.bundle;
        }
        std::string line = "    - {name: line_w" + std::to_string(w->id) + "_s" +
                           std::to_string(k) + "_p" + std::to_string(p + 1) + ", circuit: line_w" +
                           std::to_string(w->id) + ", from: " + vec(a) + ", to: " + vec(b) +
                           ", sag: " + num(sag, 3) + ", radius: " + num(c.conductor_radius_m) +
                           ", conductors: " + std::to_string(info.bundle);
        if (spacing > 0.0) line += ", spacing: " + num(spacing);
        lines_.push_back(line + "}");
      }
    }
    if (any) ++out_.power_lines;
  }
}

void Importer::takeBuildings() {
  for (const OsmArea& a : x_.buildings) {
    bool all_inside = true;
    for (const OsmPolygon& p : a.polygons) {
      for (const LatLon& q : p.outer) all_inside = all_inside && inside(q);
      for (const auto& h : p.inners) {
        for (const LatLon& q : h) all_inside = all_inside && inside(q);
      }
    }
    if (!all_inside) continue;
    std::vector<Footprint> polygons;
    const auto ring = [&](const std::vector<LatLon>& r) {
      std::vector<Eigen::Vector2d> out;
      for (std::size_t k = 0; k + 1 < r.size() || (r.size() == 1 && k == 0); ++k) {
        checkNode(0, r[k], (a.ref() + ": a").c_str());
        const Eigen::Vector2d q = local(r[k]);
        if (out.empty() || (q - out.back()).norm() > 0.0) out.push_back(q);
      }
      if (out.size() > 1 && (out.front() - out.back()).norm() == 0.0) out.pop_back();
      return out;
    };
    for (const OsmPolygon& p : a.polygons) {
      Footprint f;
      f.outer = ring(p.outer);
      for (const auto& h : p.inners) f.holes.push_back(ring(h));
      polygons.push_back(std::move(f));
    }
    const std::string problem = footprintProblem(polygons);
    if (!problem.empty()) fail(a.ref() + ": its footprint is not a valid polygon: " + problem);
    double height = 0.0;
    const std::string h_tag = tagOr(a.tags, "height"), l_tag = tagOr(a.tags, "building:levels");
    if (!h_tag.empty()) {
      if (!parseMetres(h_tag, height) || !(height > 0.0 && height <= kMaxBuildingHeight_m)) {
        fail(a.ref() + ": height=" + h_tag + " is not a building height in (0, " +
             num(kMaxBuildingHeight_m) + "] metres");
      }
    } else if (!l_tag.empty()) {
      double levels = 0.0;
      if (!parseMetres(l_tag, levels) || !(levels > 0.0 && levels <= kMaxLevels)) {
        fail(a.ref() + ": building:levels=" + l_tag + " is not a number of storeys in (0, " +
             num(kMaxLevels) + "]");
      }
      height = levels * kStoreyHeight_m;
    } else {
      height = defaultBuildingHeight_m(tagOr(a.tags, "building"));
    }
    // Centred on the outer ring's mean, based on the lowest ground under the outline.
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& q : polygons.front().outer) centre += q;
    centre /= static_cast<double>(polygons.front().outer.size());
    double base = std::numeric_limits<double>::infinity();
    for (const Footprint& f : polygons) {
      for (const Eigen::Vector2d& q : f.outer) base = std::min(base, ground_m(q, a.ref()));
    }
    for (Footprint& f : polygons) {
      for (Eigen::Vector2d& q : f.outer) q -= centre;
      for (auto& h : f.holes) {
        for (Eigen::Vector2d& q : h) q -= centre;
      }
    }
    const std::string file = std::string("building_") + a.type + std::to_string(a.id) + ".obj";
    meshes_[file] =
        objText(extrudeFootprint(polygons, 0.0, height),
                a.ref() + ", building=" + tagOr(a.tags, "building") + ", " + num(height, 2) + " m");
    top_m_ = std::max(top_m_, base + height);
    objects_.push_back("    - {name: building_" + std::string(1, a.type) + std::to_string(a.id) +
                       ", class: building, mesh: " + o_.mesh_folder + "/" + file +
                       ", position: " + vec({centre.x(), centre.y(), base}) + "}");
    ++out_.buildings;
  }
}

void Importer::takeTrees() {
  bool any = false;
  const auto tree = [&](const std::string& name, const Eigen::Vector2d& xy, double height) {
    const double z = ground_m(xy, name);
    objects_.push_back("    - {name: " + name + ", class: tree, mesh: " + o_.mesh_folder +
                       "/tree.obj, scale: " + num(height / kTreeMeshHeight_m) +
                       ", position: " + vec({xy.x(), xy.y(), z}) + "}");
    top_m_ = std::max(top_m_, z + height);
    any = true;
  };
  for (const OsmNode& n : x_.trees) {
    if (!inside(n.p)) continue;
    checkNode(n.id, n.p, "tree");
    double h = kLoneTreeHeight_m;
    if (!n.height.empty() && (!parseMetres(n.height, h) || !(h > 0.0 && h <= kMaxTreeHeight_m))) {
      fail("node " + std::to_string(n.id) + ": height=" + n.height +
           " is not a tree height in (0, " + num(kMaxTreeHeight_m) + "] metres");
    }
    tree("tree_n" + std::to_string(n.id), local(n.p), h);
    ++out_.trees;
  }
  // Forests: a jittered grid of kForestCell_m cells over the area, one tree a cell where its
  // point falls inside the area and the selection.
  double estimate = 0.0;
  struct Forest {
    const OsmArea* area;
    std::vector<Footprint> polygons;
    Eigen::AlignedBox2d box;
  };
  std::vector<Forest> forests;
  const std::vector<OsmArea> none;
  for (const OsmArea& a : o_.forest_trees ? x_.forests : none) {
    Forest f{&a, {}, {}};
    for (const OsmPolygon& p : a.polygons) {
      Footprint fp;
      const auto ring = [&](const std::vector<LatLon>& r) {
        std::vector<Eigen::Vector2d> out;
        for (std::size_t k = 0; k + 1 < r.size(); ++k) {
          if (std::abs(r[k].lat_deg - frame_->origin().lat_deg) > 5.0 ||
              std::abs(r[k].lon_deg - frame_->origin().lon_deg) > 10.0) {
            return std::vector<Eigen::Vector2d>{};
          }
          const Eigen::Vector2d q = local(r[k]);
          if (out.empty() || (q - out.back()).norm() > 0.0) out.push_back(q);
        }
        return out;
      };
      fp.outer = ring(p.outer);
      if (fp.outer.size() < 3) continue;
      for (const auto& h : p.inners) {
        auto hole = ring(h);
        if (hole.size() >= 3) fp.holes.push_back(std::move(hole));
      }
      for (const Eigen::Vector2d& q : fp.outer) f.box.extend(q);
      f.polygons.push_back(std::move(fp));
    }
    if (f.polygons.empty()) continue;
    f.box = f.box.intersection(region_xy_);
    if (f.box.isEmpty()) continue;
    const std::string problem = footprintProblem(f.polygons);
    if (!problem.empty())
      fail(a.ref() + ": its outline (a forest) is not a valid polygon: " + problem);
    estimate += f.box.volume() / (kForestCell_m * kForestCell_m);
    forests.push_back(std::move(f));
  }
  if (estimate > static_cast<double>(kMaxObjects) && !o_.load.allow_large) {
    fail("the forests of the selection would take up to " + formatCount(estimate) +
         " trees (one per " + num(kForestCell_m) + " m square); at most " +
         formatCount(static_cast<double>(kMaxObjects)) +
         " objects a world (--allow-large lifts this)");
  }
  for (const Forest& f : forests) {
    const std::int64_t i0 = static_cast<std::int64_t>(std::floor(f.box.min().x() / kForestCell_m));
    const std::int64_t i1 = static_cast<std::int64_t>(std::floor(f.box.max().x() / kForestCell_m));
    const std::int64_t j0 = static_cast<std::int64_t>(std::floor(f.box.min().y() / kForestCell_m));
    const std::int64_t j1 = static_cast<std::int64_t>(std::floor(f.box.max().y() / kForestCell_m));
    int k = 0;
    for (std::int64_t j = j0; j <= j1; ++j) {
      for (std::int64_t i = i0; i <= i1; ++i) {
        CellStream u(o_.seed, f.area->id * 2 + (f.area->type == 'r'), i, j);
        const Eigen::Vector2d q((i + u.uniform()) * kForestCell_m,
                                (j + u.uniform()) * kForestCell_m);
        const double h = kForestTreeMin_m + (kForestTreeMax_m - kForestTreeMin_m) * u.uniform();
        if (!footprintContains(f.polygons, q) || !insideLocal(q)) continue;
        tree("forest_" + std::string(1, f.area->type) + std::to_string(f.area->id) + "_t" +
                 std::to_string(++k),
             q, h);
        ++out_.forest_trees;
      }
    }
  }
  if (any) meshes_["tree.obj"] = objText(treeMesh(), "tree: trunk and crown, 10 m (docs/osm.md)");
}

void Importer::takeAerialways() {
  for (const OsmWay& w : x_.aerialways) {
    for (std::size_t k = 0; k + 1 < w.points.size(); ++k) {
      if (!inside(w.points[k]) || !inside(w.points[k + 1])) continue;
      checkNode(w.node_ids[k], w.points[k], "aerialway");
      checkNode(w.node_ids[k + 1], w.points[k + 1], "aerialway");
      Eigen::Vector3d a, b;
      const Eigen::Vector2d pa = local(w.points[k]), pb = local(w.points[k + 1]);
      if ((pb - pa).norm() < 1.0) continue;
      const std::string what = "aerialway way " + std::to_string(w.id);
      a << pa, ground_m(pa, what) + kAerialwayHeight_m;
      b << pb, ground_m(pb, what) + kAerialwayHeight_m;
      const double span = (pb - pa).norm();
      double sag = kAerialwayCatenary_m * (std::cosh(span / (2.0 * kAerialwayCatenary_m)) - 1.0);
      for (int q = 1; q <= 9; ++q) {
        const double s = q / 10.0;
        const Eigen::Vector3d chord = a + s * (b - a);
        const double g = dem_ ? ground_m(chord.head<2>(), what) : 0.0;
        sag = std::min(sag, (chord.z() - g - kAerialwayClearance_m) / (4.0 * s * (1.0 - s)));
      }
      sag = std::max(sag, 0.0);
      out_.capsules += Catenary(a, b, sag).segmentCount(kMaxCapsuleLength_m);
      top_m_ = std::max({top_m_, a.z(), b.z()});
      lines_.push_back("    - {name: aerialway_w" + std::to_string(w.id) + "_s" +
                       std::to_string(k) + ", circuit: aerialway_w" + std::to_string(w.id) +
                       ", from: " + vec(a) + ", to: " + vec(b) + ", sag: " + num(sag, 3) +
                       ", radius: " + num(kAerialwayRadius_m) + "}");
      ++out_.aerialway_spans;
    }
  }
}

void Importer::buildTerrain() {
  if (!dem_) return;
  const Eigen::AlignedBox2d box(region_xy_.min() - Eigen::Vector2d::Constant(5.0),
                                region_xy_.max() + Eigen::Vector2d::Constant(5.0));
  const double area = box.volume();
  // As fine as the DEM (but not below kTerrainMinStep_m) within the mesh's triangle limit.
  double step = std::max({dem_->pixelSize_m(), kTerrainMinStep_m,
                          std::sqrt(2.0 * area / (0.9 * InputLimits::kMaxTrianglesPerMesh))});
  const int nx = static_cast<int>(std::ceil(box.sizes().x() / step)) + 1;
  const int ny = static_cast<int>(std::ceil(box.sizes().y() / step)) + 1;
  std::vector<double> z(static_cast<std::size_t>(nx) * ny);
  double lo = std::numeric_limits<double>::infinity();
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d q(box.min().x() + i * step, box.min().y() + j * step);
      z[static_cast<std::size_t>(j) * nx + i] = ground_m(q, "the terrain");
      lo = std::min(lo, z[static_cast<std::size_t>(j) * nx + i]);
    }
  }
  ground_min_m_ = lo;
  meshes_["terrain.obj"] =
      objText(terrainMesh(z, nx, ny, box.min().x(), box.min().y(), step, lo - kTerrainSkirt_m),
              "terrain from " + dem_->path() + ", " + num(step, 2) + " m grid, " +
                  std::to_string(nx) + " x " + std::to_string(ny) + " points (docs/osm.md)");
  terrain_line_ = "    - {name: terrain, class: hill, mesh: " + o_.mesh_folder +
                  "/terrain.obj, position: [0, 0, 0]}";
}

std::string Importer::yaml() const {
  std::ostringstream y;
  // The schema line of the shipped files (docs/format.md), for a world in worlds/.
  y << "# yaml-language-server: $schema=../docs/uavsim.schema.json\n";
  y << "# Imported from OpenStreetMap (docs/osm.md). Data (c) OpenStreetMap contributors, ODbL "
       "1.0\n# (https://opendatacommons.org/licenses/odbl/). Towers, conductors, building heights "
       "and forest trees\n# follow the defaults of docs/osm.md (chosen, not measured).\n";
  y << "# Made by " << o_.command_line << "\n";
  y << "world:\n";
  y << "  name: " << o_.world_name << "\n";
  y << "  geo:\n";
  y << "    origin: {lat: " << num(frame_->origin().lat_deg, 7)
    << ", lon: " << num(frame_->origin().lon_deg, 7) << ", alt_m: " << num(alt_m_, 3) << "}\n";
  y << "    crs: " << quoted(frame_->crs()) << "\n";
  y << "    source: " << quoted(x_.source + (dem_ ? "; terrain: " + dem_->path() : "")) << "\n";
  y << "    attribution: " << quoted("\xC2\xA9 OpenStreetMap contributors") << "\n";
  const Eigen::Vector3d lo(region_xy_.min().x(), region_xy_.min().y(), ground_min_m_);
  const Eigen::Vector3d hi(region_xy_.max().x(), region_xy_.max().y(), top_m_ + kHeadroom_m);
  y << "  bounds: {min: " << vec(lo) << ", max: " << vec(hi) << "}\n";
  if (!dem_) y << "  ground: {height: 0}\n";
  y << "  objects:\n";
  if (terrain_line_) y << *terrain_line_ << "\n";
  for (const std::string& o : objects_) y << o << "\n";
  if (objects_.empty() && !terrain_line_) y << "    []\n";
  y << "  power_lines:\n";
  for (const std::string& l : lines_) y << l << "\n";
  if (lines_.empty()) y << "    []\n";
  return y.str();
}

void Importer::checkLimits() const {
  if (o_.load.allow_large) return;
  if (out_.capsules > static_cast<double>(InputLimits::kMaxCapsulesPerWorld)) {
    fail("the selection's conductors would need " + formatCount(out_.capsules) + " capsules of " +
         num(kMaxCapsuleLength_m) + " m (" + std::to_string(out_.spans) + " spans, " +
         std::to_string(out_.aerialway_spans) + " aerialway spans); a world holds at most " +
         formatCount(static_cast<double>(InputLimits::kMaxCapsulesPerWorld)) +
         ": select less (--bbox, --from-tower/--to-tower), or --allow-large lifts this");
  }
  const double objects = static_cast<double>(objects_.size());
  if (objects > static_cast<double>(kMaxObjects)) {
    fail("the selection would make " + formatCount(objects) + " objects; at most " +
         formatCount(static_cast<double>(kMaxObjects)) + " (--allow-large lifts this)");
  }
}

ImportedWorld Importer::run() {
  resolveSelection();
  if (dem_) {
    // The origin's height: the lowest DEM height over the region, so that z is the height above
    // the lowest ground (buildTerrain measures from it).
    double lo = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 20; ++j) {
      for (int i = 0; i <= 20; ++i) {
        const Eigen::Vector2d q =
            region_xy_.min() +
            Eigen::Vector2d(i / 20.0 * region_xy_.sizes().x(), j / 20.0 * region_xy_.sizes().y());
        lo = std::min(lo, ground_m(q, "the terrain"));
      }
    }
    alt_m_ = std::floor(lo);
  }
  takeTowersAndSpans();
  takeBuildings();
  takeTrees();
  takeAerialways();
  if (out_.towers + out_.buildings + out_.trees + out_.forest_trees + out_.aerialway_spans == 0) {
    fail("the selection holds no towers, buildings, trees or aerialways");
  }
  checkLimits();
  buildTerrain();
  out_.yaml = yaml();
  if (!o_.load.allow_large &&
      static_cast<double>(out_.yaml.size()) > static_cast<double>(InputLimits::kMaxYamlFileBytes)) {
    fail("the world file would be " + formatBytes(static_cast<double>(out_.yaml.size())) +
         "; the loader reads at most " +
         formatBytes(static_cast<double>(InputLimits::kMaxYamlFileBytes)) +
         " (select less, or --allow-large lifts this)");
  }
  for (const auto& [name, text] : meshes_) out_.mesh_files.emplace_back(name, text);
  return std::move(out_);
}

}  // namespace

std::string objText(const TriangleMesh& mesh, const std::string& comment) {
  std::ostringstream out;
  out << "# " << comment << "\n# Generated by uavsim import-osm; metres, z up.\n";
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(mesh.vertices_m.size());
  int next = 1;
  for (std::size_t k = 0; k < mesh.vertices_m.size(); ++k) {
    const Eigen::Vector3d& v = mesh.vertices_m[k];
    const auto [it, fresh] = index.emplace(std::array<double, 3>{v.x(), v.y(), v.z()}, next);
    if (fresh) {
      out << "v " << num(v.x()) << " " << num(v.y()) << " " << num(v.z()) << "\n";
      ++next;
    }
    remap[k] = it->second;
  }
  for (const Eigen::Vector3i& t : mesh.triangles) {
    out << "f " << remap[t.x()] << " " << remap[t.y()] << " " << remap[t.z()] << "\n";
  }
  return out.str();
}

ImportedWorld importOsmWorld(const std::string& osm_path, const OsmExtract& extract,
                             const ImportOptions& options, const Dem* dem) {
  return Importer(osm_path, extract, options, dem).run();
}

}  // namespace uavsim::sim::geo
