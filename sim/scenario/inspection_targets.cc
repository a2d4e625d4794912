#include "sim/scenario/inspection_targets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <variant>

namespace uavsim::sim {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGroundMargin_m = 1e-3;

// A shape's surface as pieces to draw from by area: triangles (a mesh, a voxel surface, a box's
// faces as two each) or, for the round shapes, their exact surfaces.
struct Triangle {
  Eigen::Vector3d a, b, c;  // object frame
  double area() const { return 0.5 * (b - a).cross(c - a).norm(); }
};

std::vector<Triangle> boxTriangles(const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d h = 0.5 * size_m;
  std::vector<Triangle> out;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (const double side : {-1.0, 1.0}) {
      Eigen::Vector3d corner[4];
      for (int k = 0; k < 4; ++k) {
        corner[k](axis) = side * h(axis);
        corner[k](u) = (k == 1 || k == 2 ? 1.0 : -1.0) * h(u);
        corner[k](v) = (k >= 2 ? 1.0 : -1.0) * h(v);
      }
      // Wound so that the normal points out of the box.
      const bool outward = (corner[1] - corner[0]).cross(corner[2] - corner[0])(axis) * side > 0.0;
      if (!outward) std::swap(corner[1], corner[3]);
      out.push_back({corner[0], corner[1], corner[2]});
      out.push_back({corner[0], corner[2], corner[3]});
    }
  }
  return out;
}

std::vector<Triangle> meshTriangles(const TriangleMesh& mesh) {
  std::vector<Triangle> out;
  out.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles) {
    out.push_back({mesh.vertices_m[t.x()], mesh.vertices_m[t.y()], mesh.vertices_m[t.z()]});
  }
  return out;
}

double surfaceArea_m2(const Shape& shape) {
  if (const auto* s = std::get_if<SphereShape>(&shape))
    return 4.0 * kPi * s->radius_m * s->radius_m;
  if (const auto* c = std::get_if<CylinderShape>(&shape)) {
    return 2.0 * kPi * c->radius_m * (c->height_m + c->radius_m);
  }
  double area = 0.0;
  if (const auto* b = std::get_if<BoxShape>(&shape)) {
    const Eigen::Vector3d& e = b->size_m;
    return 2.0 * (e.x() * e.y() + e.y() * e.z() + e.x() * e.z());
  }
  const TriangleMesh* mesh = nullptr;
  if (const auto* m = std::get_if<MeshShape>(&shape)) mesh = m->mesh.get();
  if (const auto* v = std::get_if<VoxelShape>(&shape)) mesh = v->surface.get();
  if (mesh) {
    for (const Triangle& t : meshTriangles(*mesh)) area += t.area();
  }
  return area;
}

std::size_t sampleCount(double area_m2) {
  return static_cast<std::size_t>(std::ceil(area_m2 * kInspectionSamplesPerM2));
}

double conductorLength_m(const PowerLine& line) {
  double length = 0.0;
  for (const auto& points : line.conductor_points_W) {
    for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  }
  return length;
}

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return unit_(gen_); }

  // `count` points of the object's surface (object frame) with their outward normals.
  void drawSurface(const Shape& shape, std::size_t count, std::vector<SurfacePoint>& out) {
    if (const auto* s = std::get_if<SphereShape>(&shape)) {
      for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector3d n = unitVector();
        out.push_back({s->radius_m * n, n, 0.0});
      }
      return;
    }
    if (const auto* c = std::get_if<CylinderShape>(&shape)) {
      const double side = c->height_m, caps = c->radius_m;  // areas in the ratio h : r
      for (std::size_t i = 0; i < count; ++i) {
        const double phi = 2.0 * kPi * uniform();
        if (uniform() * (side + caps) < side) {
          const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0.0);
          out.push_back({c->radius_m * n + Eigen::Vector3d(0, 0, (uniform() - 0.5) * side), n, 0});
        } else {
          const double r = c->radius_m * std::sqrt(uniform());
          const double z = uniform() < 0.5 ? -0.5 * side : 0.5 * side;
          out.push_back(
              {{r * std::cos(phi), r * std::sin(phi), z}, {0.0, 0.0, z < 0 ? -1.0 : 1.0}, 0});
        }
      }
      return;
    }
    std::vector<Triangle> triangles;
    if (const auto* b = std::get_if<BoxShape>(&shape)) triangles = boxTriangles(b->size_m);
    if (const auto* m = std::get_if<MeshShape>(&shape); m && m->mesh) {
      triangles = meshTriangles(*m->mesh);
    }
    if (const auto* v = std::get_if<VoxelShape>(&shape); v && v->surface) {
      triangles = meshTriangles(*v->surface);
    }
    std::vector<double> cumulative;
    cumulative.reserve(triangles.size());
    double total = 0.0;
    for (const Triangle& t : triangles) cumulative.push_back(total += t.area());
    if (total <= 0.0) return;
    for (std::size_t i = 0; i < count; ++i) {
      const auto at = std::upper_bound(cumulative.begin(), cumulative.end(), uniform() * total);
      const Triangle& t =
          triangles[std::min<std::size_t>(at - cumulative.begin(), triangles.size() - 1)];
      double u = uniform(), v = uniform();
      if (u + v > 1.0) {
        u = 1.0 - u;
        v = 1.0 - v;
      }
      const Eigen::Vector3d n = (t.b - t.a).cross(t.c - t.a).normalized();
      out.push_back({t.a + u * (t.b - t.a) + v * (t.c - t.a), n, 0.0});
    }
  }

 private:
  Eigen::Vector3d unitVector() {
    const double z = 2.0 * uniform() - 1.0, phi = 2.0 * kPi * uniform();
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    return {rho * std::cos(phi), rho * std::sin(phi), z};
  }

  std::mt19937_64 gen_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
};

}  // namespace

InspectionTargetSet inspectionTargets(const World& world) {
  InspectionTargetSet set;
  const bool marked = std::any_of(world.objects.begin(), world.objects.end(),
                                  [](const WorldObject& o) { return o.inspect.value_or(false); });
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& o = world.objects[i];
    const bool by_class =
        o.object_class == ObjectClass::kTower || o.object_class == ObjectClass::kLine;
    if (marked ? o.inspect.value_or(false) : o.inspect.value_or(by_class)) set.objects.push_back(i);
  }
  if (!marked) {
    for (std::size_t i = 0; i < world.power_lines.size(); ++i) set.power_lines.push_back(i);
  }
  return set;
}

double inspectionSampleEstimate(const World& world) {
  const InspectionTargetSet set = inspectionTargets(world);
  double n = 0.0;
  for (const std::size_t i : set.objects) {
    n += static_cast<double>(sampleCount(surfaceArea_m2(world.objects[i].shape)));
  }
  for (const std::size_t i : set.power_lines) {
    n += std::ceil(conductorLength_m(world.power_lines[i]) / kConductorSampleSpacing_m) +
         static_cast<double>(world.power_lines[i].conductor_points_W.size());
  }
  return n;
}

InspectionSamples sampleInspectionTargets(const World& world, std::uint64_t seed) {
  const InspectionTargetSet set = inspectionTargets(world);
  InspectionSamples out;
  Sampler sampler(seed);
  const double ground_z = world.ground_height_m.value_or(-std::numeric_limits<double>::infinity());
  const auto add = [&](std::string name, std::string class_name,
                       const std::vector<SurfacePoint>& points) {
    InspectionTarget target{std::move(name), std::move(class_name), out.samples.size(), 0};
    const int index = static_cast<int>(out.targets.size());
    for (const SurfacePoint& p : points) {
      if (p.p_W.z() <= ground_z + kGroundMargin_m) continue;
      out.samples.push_back({p, index});
    }
    target.count = out.samples.size() - target.first;
    out.targets.push_back(std::move(target));
  };
  std::vector<SurfacePoint> points;
  for (const std::size_t i : set.objects) {
    const WorldObject& o = world.objects[i];
    points.clear();
    sampler.drawSurface(o.shape, sampleCount(surfaceArea_m2(o.shape)), points);
    for (SurfacePoint& p : points) {
      p.p_W = o.X_WO * p.p_W;
      p.dir_W = (o.X_WO.linear() * p.dir_W).normalized();
    }
    add(o.name, objectClassName(o.object_class), points);
  }
  for (const std::size_t i : set.power_lines) {
    const PowerLine& line = world.power_lines[i];
    points.clear();
    for (const auto& polyline : line.conductor_points_W) {
      // Every kConductorSampleSpacing_m of arc length, the first half a spacing in.
      double next_m = 0.5 * kConductorSampleSpacing_m, walked_m = 0.0;
      for (std::size_t k = 1; k < polyline.size(); ++k) {
        const Eigen::Vector3d chord = polyline[k] - polyline[k - 1];
        const double length = chord.norm();
        if (length <= 0.0) continue;
        while (next_m <= walked_m + length) {
          const double s = (next_m - walked_m) / length;
          points.push_back({polyline[k - 1] + s * chord, chord / length, line.radius_m});
          next_m += kConductorSampleSpacing_m;
        }
        walked_m += length;
      }
    }
    add(line.name, "line", points);
  }
  return out;
}

}  // namespace uavsim::sim
