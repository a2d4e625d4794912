#include "sim/world/world_range.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sim/physics/ray_shapes.h"
#include "sim/scenario/scenario.h"
#include "sim/sensors/range_sensor.h"

namespace uavsim::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<std::string> shippedWorlds() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(fs::path(UAVSIM_SOURCE_DIR) / "worlds")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Moller-Trumbore in double precision: the range to triangle (a, b, c), or +inf.
double rayTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                   const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d e2 = c - a;
  const Eigen::Vector3d p = d.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0) return kInf;
  const Eigen::Vector3d s = o - a;
  const double u = s.dot(p) / det;
  if (u < 0.0 || u > 1.0) return kInf;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return kInf;
  const double t = e2.dot(q) / det;
  return t >= 0.0 ? t : kInf;
}

double rayMesh(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const TriangleMesh& m,
               const Eigen::Isometry3d& X_WO) {
  const Eigen::Vector3d o_O = X_WO.inverse() * o;
  const Eigen::Vector3d d_O = X_WO.linear().transpose() * d;
  const Eigen::AlignedBox3d box = m.bounds();
  if (rayBoxEntry(o_O - box.center(), d_O, 0.5 * box.sizes()) == kInf) return kInf;
  double best = kInf;
  for (const Eigen::Vector3i& t : m.triangles) {
    best = std::min(
        best, rayTriangle(o_O, d_O, m.vertices_m[t[0]], m.vertices_m[t[1]], m.vertices_m[t[2]]));
  }
  return best;
}

// The exact range of the shape(s) with `tag` along the ray (brute force, double precision), the
// reference both casters are held to.
double exactRange(const World& world, const RangeSensorParams& sensor, int tag,
                  const Eigen::Vector3d& o, const Eigen::Vector3d& d, double L) {
  const auto local = [&](const Eigen::Isometry3d& X_WO) {
    return std::make_pair(X_WO.inverse() * o, Eigen::Vector3d(X_WO.linear().transpose() * d));
  };
  double t = kInf;
  if (tag >= 0) {
    const WorldObject& obj = world.objects[static_cast<std::size_t>(tag)];
    // Named, not a structured binding: clang 14 cannot capture those in a lambda.
    const std::pair<Eigen::Vector3d, Eigen::Vector3d> ray_O = local(obj.X_WO);
    const Eigen::Vector3d& o_O = ray_O.first;
    const Eigen::Vector3d& d_O = ray_O.second;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, BoxShape>) {
            t = rayBoxEntry(o_O, d_O, 0.5 * s.size_m);
          } else if constexpr (std::is_same_v<T, SphereShape>) {
            t = raySphereEntry(o, d, obj.X_WO.translation(), s.radius_m);
          } else if constexpr (std::is_same_v<T, CylinderShape>) {
            t = rayCylinderEntry(o_O, d_O, s.radius_m, 0.5 * s.height_m);
          } else if constexpr (std::is_same_v<T, MeshShape>) {
            t = rayMesh(o, d, *s.mesh, obj.X_WO);
          } else {
            t = rayMesh(o, d, *s.surface, obj.X_WO);
          }
        },
        obj.shape);
  } else if (tag == kRangeTagLine) {
    for (const PowerLine& line : world.power_lines) {
      for (const Capsule& c : line.capsules) {
        t = std::min(t, beamWireRange(o, d, L, c.a_W, c.b_W, c.radius_m, sensor.beam_divergence_rad,
                                      sensor.min_return_fraction));
      }
    }
  } else if (tag == kRangeTagPad) {
    for (const LandingPad& pad : world.landing_pads) {
      const Eigen::Vector3d c = pad.position_W - Eigen::Vector3d(0, 0, 0.05);
      t = std::min(t, rayBoxEntry(o - c, d, {0.5 * pad.size_m.x(), 0.5 * pad.size_m.y(), 0.05}));
    }
  } else if (tag == kRangeTagGround && world.ground_height_m) {
    if (d.z() < 0.0) t = (*world.ground_height_m - o.z()) / d.z();
  }
  return t <= L ? t : kInf;
}

// Every tag of `world`'s shapes.
std::vector<int> tagsOf(const World& world) {
  std::vector<int> tags = {kRangeTagGround, kRangeTagLine, kRangeTagPad};
  for (std::size_t i = 0; i < world.objects.size(); ++i) tags.push_back(static_cast<int>(i));
  return tags;
}

bool exactShape(const World& world, int tag) {
  if (tag < 0) return true;
  const Shape& s = world.objects[static_cast<std::size_t>(tag)].shape;
  return !std::holds_alternative<MeshShape>(s) && !std::holds_alternative<VoxelShape>(s);
}

// How far Bullet's range may be from the exact one: conductors are tested by the same code;
// boxes and meshes to 1e-5 m and 5e-5 m (its triangle test accepts hits a little outside a
// triangle's edges, in the next triangle's plane); cylinders and spheres to 5e-4 m (its GJK-based
// convex cast stops within a tolerance of the surface). Near the edges of boxes and cylinders
// Bullet's collision margin (0.04 m) rounds them off, and there its range may be off by up to
// the margin (kBulletMargin_m).
double bulletTolerance(const World& world, int tag) {
  if (tag == kRangeTagLine) return 0.0;
  if (tag < 0) return 1e-5;
  const Shape& s = world.objects[static_cast<std::size_t>(tag)].shape;
  if (std::holds_alternative<BoxShape>(s)) return 1e-5;
  return exactShape(world, tag) ? 5e-4 : 5e-5;
}
constexpr double kBulletMargin_m = 0.04;

// For every shipped world, the default lidar's scan (16 x 180 beams, 100 m) from 8 points in
// free space, every seventh beam: the Embree caster's nearest hit is the exact one (brute force
// over every shape in double precision): within 1e-9 m on the exact shapes (boxes, spheres,
// cylinders, conductors, pads, the ground), 1e-6 m on meshes, and on the same shape, or on
// another whose exact range is the same (a tie: touching objects, a hill on the ground). Bullet's
// is within its own tolerance of the same (bulletTolerance).
TEST(WorldRange, TheEmbreeCasterIsExactAndAgreesWithBulletOnEveryShippedWorld) {
  const RangeSensor lidar(rangeSensorDefaults(RangeSensorType::kLidar), 1);
  const RangeSensorParams& p = lidar.params();
  for (const std::string& path : shippedWorlds()) {
    SCOPED_TRACE(path);
    const World world = loadWorld(path);
    const RayCaster embree = worldCaster(world, p);
    BulletRayCaster bullet;
    addWorldToBulletCaster(world, p, bullet);
    const std::vector<int> tags = tagsOf(world);
    std::map<std::string, int> hits_by_kind;
    int rays = 0;
    int ties = 0;
    int rounded = 0;  // Bullet's hits on a rounded edge
    const Eigen::Vector3d lo = world.bounds.min_W;
    const Eigen::Vector3d size = world.bounds.max_W - lo;
    std::vector<RayHit> e;
    std::vector<RayHit> b;
    for (int i = 0; i < 4; ++i) {
      for (int k = 0; k < 2; ++k) {
        // Off the worlds' round numbers, so that no beam grazes a shape's edge.
        const Eigen::Vector3d o = lo + Eigen::Vector3d((i + 0.5) / 4 * size.x() + 0.137,
                                                       (0.3 + 0.4 * k) * size.y() + 0.291,
                                                       std::min(8.0, 0.5 * size.z()) + 0.053);
        // In free space only: a sensor inside a solid is blind (range 0) in Embree's and the
        // exact reference's answer, not in Bullet's.
        bool inside = false;
        for (const int tag : tags) inside |= exactRange(world, p, tag, o, {0, 0, 1}, 1e3) == 0.0;
        if (inside) continue;
        embree.cast(o, lidar.beams_S(), p.max_range_m, e);
        bullet.cast(o, lidar.beams_S(), p.max_range_m, b);
        for (std::size_t r = 0; r < e.size(); r += 7) {
          const Eigen::Vector3d& d = lidar.beams_S()[r];
          double t_ref = kInf;
          for (const int tag : tags)
            t_ref = std::min(t_ref, exactRange(world, p, tag, o, d, 100.0));
          ++rays;
          if (t_ref == kInf) {
            EXPECT_EQ(e[r].tag, -1) << o.transpose() << " beam " << r;
            EXPECT_EQ(b[r].tag, -1) << o.transpose() << " beam " << r;
            continue;
          }
          ASSERT_NE(e[r].tag, -1) << o.transpose() << " beam " << r;
          ++hits_by_kind[std::to_string(exactShape(world, e[r].tag))];
          const double tol = exactShape(world, e[r].tag) ? 1e-9 : 1e-6;
          EXPECT_NEAR(e[r].range_m, t_ref, tol) << o.transpose() << " beam " << r;
          EXPECT_NEAR(exactRange(world, p, e[r].tag, o, d, 100.0), t_ref, tol)
              << "tag " << e[r].tag << " beam " << r;
          ASSERT_NE(b[r].tag, -1) << o.transpose() << " beam " << r;
          const double bullet_tol = bulletTolerance(world, b[r].tag);
          const double off_m = std::abs(b[r].range_m - e[r].range_m);
          if (off_m > bullet_tol) {
            ++rounded;
            EXPECT_LE(off_m, kBulletMargin_m) << "tag " << b[r].tag << " beam " << r;
          }
          if (b[r].tag != e[r].tag) {
            ++ties;
            EXPECT_NEAR(exactRange(world, p, b[r].tag, o, d, 100.0), t_ref, bullet_tol)
                << "tags " << e[r].tag << " and " << b[r].tag << " beam " << r;
          }
        }
      }
    }
    std::printf("%s: %d rays, %d ties, %d rounded;", path.c_str(), rays, ties, rounded);
    for (const auto& [k, v] : hits_by_kind) std::printf(" %s %d", k.c_str(), v);
    std::printf("\n");
    EXPECT_LE(rounded, rays / 200);
  }
}

// The beam-footprint rule for thin conductors is the same in both casters: fans of beams swept
// across the line corridor's conductors (the 15 mm phase conductors and the 8 mm earth wires),
// from 5 to 75 m away, get the same answer bit for bit, and many of them return only through the
// footprint (the beam's axis passes beside the conductor).
TEST(WorldRange, TheBeamFootprintRuleForConductorsIsTheSameInBothCasters) {
  const World world = loadWorld(std::string(UAVSIM_SOURCE_DIR) + "/worlds/line_corridor.yaml");
  const RangeSensorParams p = rangeSensorDefaults(RangeSensorType::kLidar);
  const RayCaster embree = worldCaster(world, p);
  BulletRayCaster bullet;
  addWorldToBulletCaster(world, p, bullet);
  int line_hits = 0;
  int footprint_hits = 0;
  for (const PowerLine& line : world.power_lines) {
    for (std::size_t c = 0; c < line.capsules.size(); c += 7) {
      const Capsule& wire = line.capsules[c];
      const Eigen::Vector3d mid = 0.5 * (wire.a_W + wire.b_W);
      for (const double range : {5.0, 20.0, 40.0, 60.0, 75.0}) {
        // From beside the line (y), 18 deg below it; the fan sweeps the conductor vertically.
        const Eigen::Vector3d o = mid + range * Eigen::Vector3d(0.0, -0.951, -0.309);
        const Eigen::Vector3d ahead = (mid - o).normalized();
        const Eigen::Vector3d up = ahead.cross(Eigen::Vector3d::UnitX()).normalized();
        std::vector<Eigen::Vector3d> dirs;
        const double footprint_rad = 0.5 * p.beam_divergence_rad + wire.radius_m / range;
        for (int k = -40; k <= 40; ++k) {
          dirs.push_back((ahead + up * (k / 30.0) * footprint_rad).normalized());
        }
        std::vector<RayHit> e;
        std::vector<RayHit> b;
        embree.cast(o, dirs, p.max_range_m, e);
        bullet.cast(o, dirs, p.max_range_m, b);
        for (std::size_t r = 0; r < dirs.size(); ++r) {
          EXPECT_EQ(e[r].tag, b[r].tag) << range << " m, beam " << r;
          if (e[r].tag == -1) continue;
          if (e[r].tag != kRangeTagLine) {  // a tower or a tree behind
            EXPECT_NEAR(e[r].range_m, b[r].range_m, bulletTolerance(world, b[r].tag));
            continue;
          }
          EXPECT_EQ(e[r].range_m, b[r].range_m) << range << " m, beam " << r;
          ++line_hits;
          double axis = kInf;
          for (const PowerLine& l : world.power_lines) {
            for (const Capsule& k : l.capsules) {
              axis = std::min(axis, rayCapsuleEntry(o, dirs[r], k.a_W, k.b_W, k.radius_m));
            }
          }
          footprint_hits += axis == kInf;
        }
      }
    }
  }
  std::printf("%d returns from conductors, %d through the footprint alone\n", line_hits,
              footprint_hits);
  EXPECT_GT(footprint_hits, line_hits / 4);
}

}  // namespace
}  // namespace uavsim::sim
