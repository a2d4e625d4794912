// Strict loading of world files (SCENARIO_FORMAT.md, "World file").
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "sim/scenario/catenary.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/mesh_loader.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/voxel_file.h"
#include "sim/scenario/yaml_reader.h"

namespace uavsim::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMaxCapsuleLength_m = 1.0;

Eigen::Isometry3d poseFrom(const Eigen::Vector3d& p_W, const Eigen::Vector3d& rpy_rad) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(rpy_rad.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy_rad.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy_rad.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = p_W;
  return X;
}

// Meshes scaled per object, shared by objects with the same file and scale.
class ScaledMeshes {
 public:
  std::shared_ptr<const TriangleMesh> get(const std::string& path, const Eigen::Vector3d& scale,
                                          const LoadOptions& options) {
    std::shared_ptr<const TriangleMesh> raw = loadMesh(path, options);
    if (scale == Eigen::Vector3d::Ones()) return raw;
    auto& slot = scaled_[{path, {scale.x(), scale.y(), scale.z()}}];
    if (!slot) {
      auto mesh = std::make_shared<TriangleMesh>(*raw);
      for (Eigen::Vector3d& v : mesh->vertices_m) v = v.cwiseProduct(scale);
      slot = std::move(mesh);
    }
    return slot;
  }

 private:
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const TriangleMesh>>
      scaled_;
};

class WorldReader {
 public:
  WorldReader(const YamlSource& source, World& world)
      : source_(source),
        world_(world),
        margin_m_(boundsMargin_m(world.bounds.min_W, world.bounds.max_W)) {}

  // Geometry far outside the bounds costs without being flown near (a line 1e7 m long
  // is 1e7 capsules): refuse what reaches beyond the bounds by more than the margin.
  void checkNearBounds(const MapReader& r, const YamlValue& at, const Eigen::AlignedBox3d& box_W,
                       const std::string& what) const {
    if (source_.options.allow_large) return;
    const Eigen::Vector3d lo = world_.bounds.min_W.array() - margin_m_;
    const Eigen::Vector3d hi = world_.bounds.max_W.array() + margin_m_;
    const bool inside = box_W.min().allFinite() && box_W.max().allFinite() &&
                        (box_W.min().array() >= lo.array()).all() &&
                        (box_W.max().array() <= hi.array()).all();
    if (inside) return;
    std::ostringstream m;
    m << what << " reaches beyond the world bounds [" << world_.bounds.min_W.transpose() << "] .. ["
      << world_.bounds.max_W.transpose() << "] by more than the margin of " << margin_m_
      << " m (geometry may reach at most max(" << InputLimits::kBoundsMarginMin_m << " m, "
      << InputLimits::kBoundsMarginFraction
      << " x the largest extent of the bounds) beyond them; --allow-large lifts this)";
    r.fail(at, m.str());
  }
  void checkNearBounds(const MapReader& r, const YamlValue& at, const Eigen::Vector3d& p_W,
                       const std::string& what) const {
    checkNearBounds(r, at, Eigen::AlignedBox3d(p_W, p_W), what);
  }

  void claimName(const MapReader& r, const std::string& name) {
    if (name == "ground") r.fail(r.value("name"), "'ground' is reserved for the ground plane");
    if (!names_.insert(name).second) {
      r.fail(r.value("name"),
             "duplicate name '" + name + "': objects, power lines and pads need unique names");
    }
  }

  void readObject(const YamlValue& v) {
    const MapReader r(v.node, v.path, source_);
    WorldObject o;
    o.name = r.requiredString("name");
    claimName(r, o.name);
    o.object_class = r.choice<ObjectClass>("class", ObjectClass::kGeneric,
                                           {{"tower", ObjectClass::kTower},
                                            {"tree", ObjectClass::kTree},
                                            {"building", ObjectClass::kBuilding},
                                            {"hill", ObjectClass::kHill},
                                            {"line", ObjectClass::kLine},
                                            {"pad", ObjectClass::kPad},
                                            {"generic", ObjectClass::kGeneric}});
    std::vector<std::string> kinds;
    for (const char* k : {"mesh", "box", "sphere", "cylinder", "voxels"}) {
      if (r.has(k)) kinds.push_back(k);
    }
    if (kinds.size() != 1) {
      std::string got;
      for (const std::string& k : kinds) got += (got.empty() ? "" : " and ") + k;
      r.fail(kinds.size() > 1 ? r.value(kinds[1]) : v,
             "expected exactly one shape of mesh, box, sphere, cylinder, voxels" +
                 (got.empty() ? std::string(", got none") : ", got " + got));
    }
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (r.has("scale")) {
      const YamlValue sv = r.value("scale");
      scale =
          sv.node.IsSequence()
              ? readVec3(source_, sv, Bound::positive())
              : Eigen::Vector3d::Constant(readNumber(
                    source_, sv, {0.0, 1e300, true, false, "a positive number or [sx, sy, sz]"}));
    }
    const bool uniform = scale.x() == scale.y() && scale.y() == scale.z();
    const std::string& kind = kinds.front();
    if (kind == "mesh") {
      const YamlValue mv = r.value("mesh");
      MeshShape m;
      m.file = resolveRelative(source_.file, readString(source_, mv));
      m.scale = scale;
      try {
        m.mesh = meshes_.get(m.file, scale, source_.options);
      } catch (const MeshLoadError& e) {
        r.fail(mv, e.what());
      }
      o.shape = m;
    } else if (kind == "box") {
      const MapReader b = r.map("box");
      o.shape = BoxShape{b.requiredVec3("size", Bound::positive()).cwiseProduct(scale)};
    } else if (kind == "sphere") {
      if (!uniform) r.fail(r.value("scale"), "a sphere takes a uniform scale");
      const MapReader s = r.map("sphere");
      o.shape = SphereShape{s.requiredNumber("radius", Bound::positive()) * scale.x()};
    } else if (kind == "cylinder") {
      if (scale.x() != scale.y()) {
        r.fail(r.value("scale"), "a cylinder takes the same scale along x and y");
      }
      const MapReader c = r.map("cylinder");
      o.shape = CylinderShape{c.requiredNumber("radius", Bound::positive()) * scale.x(),
                              c.requiredNumber("height", Bound::positive()) * scale.z()};
    } else {
      if (!uniform) r.fail(r.value("scale"), "voxels take a uniform scale");
      const MapReader vr = r.map("voxels");
      const YamlValue fv = vr.required("file");
      const std::string file = resolveRelative(source_.file, readString(source_, fv));
      try {
        VoxelShape vox = readVoxelFile(file, source_.options);
        if (scale.x() != 1.0) {
          vox.resolution_m *= scale.x();
          vox.origin_m *= scale.x();
          vox = rescaledSurface(std::move(vox), scale.x());
        }
        o.shape = std::move(vox);
      } catch (const VoxelFileError& e) {
        vr.fail(fv, e.what());
      }
    }
    // A voxel file places its cells itself (its origin), so its object may leave out the
    // position, as the contract's example does; every other shape needs one.
    const bool placed_by_file = kind == "voxels";
    o.X_WO = poseFrom(
        placed_by_file ? r.vec3("position", Eigen::Vector3d::Zero()) : r.requiredVec3("position"),
        r.vec3("rpy_deg", Eigen::Vector3d::Zero()) * kDegToRad);
    o.known = r.boolean("known", o.known);
    if (r.has("inspect")) o.inspect = r.boolean("inspect", false);
    const Eigen::AlignedBox3d box_W = objectBox_W(o);
    std::ostringstream what;
    what << "the object (from [" << box_W.min().transpose() << "] to [" << box_W.max().transpose()
         << "])";
    checkNearBounds(r, r.has("position") ? r.value("position") : r.value(kind), box_W, what.str());
    world_.objects.push_back(std::move(o));
  }

  static VoxelShape rescaledSurface(VoxelShape v, double s) {
    auto mesh = std::make_shared<TriangleMesh>(*v.surface);
    for (Eigen::Vector3d& p : mesh->vertices_m) p *= s;
    v.surface = std::move(mesh);
    return v;
  }

  void readLine(const YamlValue& v) {
    const MapReader r(v.node, v.path, source_);
    PowerLine l;
    l.name = r.requiredString("name");
    claimName(r, l.name);
    l.circuit = r.string("circuit", "");
    l.from_W = r.requiredVec3("from");
    checkNearBounds(r, r.value("from"), l.from_W, "the attachment point");
    l.to_W = r.requiredVec3("to");
    checkNearBounds(r, r.value("to"), l.to_W, "the attachment point");
    if ((l.to_W - l.from_W).norm() <= 0.0) r.fail(r.value("to"), "must differ from 'from'");
    l.sag_m = r.number("sag", 0.0, Bound::nonNegative());
    l.radius_m = r.number("radius", l.radius_m, Bound::positive());
    l.conductors = static_cast<int>(r.integer("conductors", 1, 1, 64));
    l.spacing_m = r.number("spacing", 0.0, Bound::nonNegative());
    if (l.conductors > 1 && l.spacing_m <= 2.0 * l.radius_m) {
      r.fail(r.has("spacing") ? r.value("spacing") : r.value("conductors"),
             "parallel conductors need a spacing larger than their diameter");
    }
    if (l.sag_m > 0.0 && (l.to_W - l.from_W).head<2>().norm() <= 0.0) {
      r.fail(r.value("sag"), "a vertical span cannot sag; use sag: 0");
    }
    // Conductors side by side, horizontally perpendicular to the span.
    Eigen::Vector3d across(-(l.to_W - l.from_W).y(), (l.to_W - l.from_W).x(), 0.0);
    across = across.norm() > 0.0 ? Eigen::Vector3d(across.normalized()) : Eigen::Vector3d::UnitX();
    for (int k = 0; k < l.conductors; ++k) {
      const Eigen::Vector3d offset = (k - 0.5 * (l.conductors - 1)) * l.spacing_m * across;
      const Catenary cat(l.from_W + offset, l.to_W + offset, l.sag_m);
      if (l.conductors > 1) {  // the spacing moves the ends too
        const YamlValue spread = r.has("spacing") ? r.value("spacing") : r.value("conductors");
        checkNearBounds(r, spread, l.from_W + offset, "the conductor's end at 'from'");
        checkNearBounds(r, spread, l.to_W + offset, "the conductor's end at 'to'");
      }
      checkNearBounds(r, r.value("sag"),
                      Eigen::Vector3d(l.from_W.x(), l.from_W.y(), cat.lowestZ_m()),
                      "the lowest point of the conductor");
      const double segments = cat.segmentCount(kMaxCapsuleLength_m);
      capsules_ += segments;
      if (!source_.options.allow_large && !(segments <= InputLimits::kMaxCapsulesPerLine &&
                                            capsules_ <= InputLimits::kMaxCapsulesPerWorld)) {
        const bool line = !(segments <= InputLimits::kMaxCapsulesPerLine);
        r.fail(r.value(l.sag_m > 0.0 ? "sag" : "to"),
               "the conductor needs " + formatCount(segments) + " capsules of " +
                   std::to_string(kMaxCapsuleLength_m).substr(0, 3) + " m" +
                   (line ? "" : " (" + formatCount(capsules_) + " in the world so far)") +
                   "; at most " +
                   formatCount(static_cast<double>(line ? InputLimits::kMaxCapsulesPerLine
                                                        : InputLimits::kMaxCapsulesPerWorld)) +
                   (line ? " per line" : " per world") + " (--allow-large lifts this)");
      }
      std::vector<Eigen::Vector3d> pts = cat.polyline(kMaxCapsuleLength_m);
      for (std::size_t i = 1; i < pts.size(); ++i)
        l.capsules.push_back({pts[i - 1], pts[i], l.radius_m});
      if (world_.ground_height_m &&
          std::any_of(pts.begin(), pts.end(), [&](const Eigen::Vector3d& p) {
            return p.z() - l.radius_m < *world_.ground_height_m;
          })) {
        r.fail(r.value("sag"), "the conductor sags below the ground (lowest point z = " +
                                   std::to_string(cat.lowestZ_m()) + " m, ground at z = " +
                                   std::to_string(*world_.ground_height_m) + " m)");
      }
      l.conductor_points_W.push_back(std::move(pts));
    }
    world_.power_lines.push_back(std::move(l));
  }

  void readPad(const YamlValue& v) {
    const MapReader r(v.node, v.path, source_);
    LandingPad p;
    p.name = r.requiredString("name");
    claimName(r, p.name);
    p.position_W = r.requiredVec3("position");
    checkNearBounds(r, r.value("position"), p.position_W, "the pad");
    const std::vector<double> size = readNumbers(source_, r.required("size"), 2, Bound::positive());
    p.size_m = {size[0], size[1]};
    world_.landing_pads.push_back(p);
  }

 private:
  const YamlSource& source_;
  World& world_;
  double margin_m_;
  double capsules_ = 0.0;
  std::set<std::string> names_;
  ScaledMeshes meshes_;
};

}  // namespace

World loadWorld(const std::string& path, const LoadOptions& options) {
  const YamlSource source{path, {}, options};
  const YAML::Node root = loadYamlFile(path, options);
  const MapReader r(topSection(root, source, "world"), "world", source);
  World w;
  w.file = path;
  w.name = r.requiredString("name");
  if (r.has("geo")) {
    const MapReader g = r.map("geo");
    const MapReader o = g.map("origin");
    g.required("origin");
    GeoReference geo;
    geo.lat_deg =
        o.requiredNumber("lat", {-90.0, 90.0, false, false, "a latitude in [-90, 90] degrees"});
    geo.lon_deg = o.requiredNumber(
        "lon", {-180.0, 180.0, false, false, "a longitude in [-180, 180] degrees"});
    geo.alt_m = o.number("alt_m", 0.0);
    geo.crs = g.string("crs", "");
    geo.source = g.string("source", "");
    geo.attribution = g.string("attribution", "");
    w.geo = geo;
  }
  const MapReader b = r.map("bounds");
  r.required("bounds");
  w.bounds.min_W = b.requiredVec3("min");
  w.bounds.max_W = b.requiredVec3("max");
  if ((w.bounds.max_W.array() <= w.bounds.min_W.array()).any()) {
    std::ostringstream m;
    m << "expected max > min on every axis, got min [" << w.bounds.min_W.transpose()
      << "] and max [" << w.bounds.max_W.transpose() << "]";
    b.fail(b.value("max"), m.str());
  }
  if (r.has("ground")) w.ground_height_m = r.map("ground").number("height", 0.0);
  WorldReader reader(source, w);
  for (const YamlValue& o : r.sequence("objects")) reader.readObject(o);
  for (const YamlValue& l : r.sequence("power_lines")) reader.readLine(l);
  for (const YamlValue& p : r.sequence("landing_pads")) reader.readPad(p);
  return w;
}

}  // namespace uavsim::sim
