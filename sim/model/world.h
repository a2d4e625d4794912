#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/model/triangle_mesh.h"

namespace uavsim::sim {

// An axis-aligned box in the world frame (ENU, metres).
struct Bounds {
  Eigen::Vector3d min_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_W = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p_W) const {
    return (p_W.array() >= min_W.array()).all() && (p_W.array() <= max_W.array()).all();
  }
};

enum class ObjectClass { kTower, kTree, kBuilding, kHill, kLine, kPad, kGeneric };
// "tower", ...
inline const char* objectClassName(ObjectClass c) {
  switch (c) {
    case ObjectClass::kTower:
      return "tower";
    case ObjectClass::kTree:
      return "tree";
    case ObjectClass::kBuilding:
      return "building";
    case ObjectClass::kHill:
      return "hill";
    case ObjectClass::kLine:
      return "line";
    case ObjectClass::kPad:
      return "pad";
    case ObjectClass::kGeneric:
      return "generic";
  }
  return "generic";
}

// Shapes in the object frame O. Box and cylinder are centred on O; a cylinder's axis
// is z_O.
struct BoxShape {
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();  // full edge lengths
};
struct SphereShape {
  double radius_m = 1.0;
};
struct CylinderShape {
  double radius_m = 1.0;
  double height_m = 1.0;
};
// Triangles in metres, z up, already scaled by the object's `scale` (mesh files are
// loaded once per process and shared; `mesh` is that shared, immutable copy when
// scale is 1).
struct MeshShape {
  std::string file;
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;
};
// Occupied cells of a voxel file; cell (i, j, k) spans
// origin + resolution * [i, i+1] x [j, j+1] x [k, k+1] in the object frame.
struct VoxelShape {
  std::string file;
  Eigen::Vector3i size_cells = Eigen::Vector3i::Zero();
  double resolution_m = 1.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3i> cells;
  // The boundary faces of the occupied cells as triangles (object frame), so physics
  // and clearance treat a voxel object like any mesh.
  std::shared_ptr<const TriangleMesh> surface;
};

using Shape = std::variant<BoxShape, SphereShape, CylinderShape, MeshShape, VoxelShape>;

struct WorldObject {
  std::string name;
  ObjectClass object_class = ObjectClass::kGeneric;
  Shape shape;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // position, rpy (z-y-x)
  // In the planner's prior map (`known: true`, the default). An unknown object is in physics,
  // clearance and collisions like any other, but the planner learns of it only by sensing it.
  bool known = true;
  // An inspection target (`inspect`; none: by its class, tower and line; docs/inspection.md).
  std::optional<bool> inspect = std::nullopt;
};

// A straight piece of conductor: a capsule from a_W to b_W.
struct Capsule {
  Eigen::Vector3d a_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_W = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

// A span of `conductors` parallel conductors, each a catenary between its attachment
// points with mid-span sag `sag_m` below the chord, `spacing_m` apart horizontally
// (perpendicular to the span). Represented as capsules no longer than 1 m.
struct PowerLine {
  std::string name;
  std::string circuit;  // the line this span belongs to (empty: none); its spans share it
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  double sag_m = 0.0;
  double radius_m = 0.015;
  int conductors = 1;
  double spacing_m = 0.0;
  std::vector<std::vector<Eigen::Vector3d>> conductor_points_W;  // polyline per conductor
  std::vector<Capsule> capsules;                                 // all conductors
};

// A flat pad whose top surface is centred at position_W.
struct LandingPad {
  std::string name;
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  Eigen::Vector2d size_m = Eigen::Vector2d::Ones();
  static constexpr double kThickness_m = 0.1;
};

// Where a world lies on Earth (world `geo`, from `uavsim import-osm`): the WGS 84 point of the
// world's origin, the height of z = 0, the projection of the world frame (a PROJ string), and
// where the data came from with its attribution, which reports carry.
struct GeoReference {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;
  std::string crs;
  std::string source;
  std::string attribution;
};

// A world as declared in a world file.
struct World {
  std::string name;
  std::string file;  // the file it was loaded from, for messages and reports
  std::optional<GeoReference> geo;
  Bounds bounds;
  std::optional<double> ground_height_m;  // a collidable plane; none when absent
  std::vector<WorldObject> objects;
  std::vector<PowerLine> power_lines;
  std::vector<LandingPad> landing_pads;

  const PowerLine* findLine(const std::string& line_name) const {
    for (const PowerLine& l : power_lines) {
      if (l.name == line_name) return &l;
    }
    return nullptr;
  }
  bool hasUnknownObjects() const {
    for (const WorldObject& o : objects) {
      if (!o.known) return true;
    }
    return false;
  }
  const LandingPad* findPad(const std::string& pad_name) const {
    for (const LandingPad& p : landing_pads) {
      if (p.name == pad_name) return &p;
    }
    return nullptr;
  }
};

}  // namespace uavsim::sim
