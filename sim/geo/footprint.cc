#include "sim/geo/footprint.h"

#include <geos_c.h>

#include <cstdarg>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace uavsim::sim::geo {
namespace {

// A GEOS context per call: GEOS's reentrant API keeps its state there, so the calls are safe
// from several threads.
class Geos {
 public:
  Geos() : h_(GEOS_init_r()) { GEOSContext_setErrorMessageHandler_r(h_, &Geos::onError, &error_); }
  ~Geos() { GEOS_finish_r(h_); }
  Geos(const Geos&) = delete;
  Geos& operator=(const Geos&) = delete;
  GEOSContextHandle_t handle() const { return h_; }
  const std::string& error() const { return error_; }

  struct Deleter {
    GEOSContextHandle_t h;
    void operator()(GEOSGeometry* g) const {
      if (g != nullptr) GEOSGeom_destroy_r(h, g);
    }
  };
  using Geometry = std::unique_ptr<GEOSGeometry, Deleter>;
  Geometry own(GEOSGeometry* g) const {
    if (g == nullptr) throw std::runtime_error("GEOS: " + error_);
    return Geometry(g, Deleter{h_});
  }

  GEOSGeometry* ring(const std::vector<Eigen::Vector2d>& points) const {
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h_, static_cast<unsigned>(points.size() + 1), 2);
    for (std::size_t i = 0; i <= points.size(); ++i) {
      const Eigen::Vector2d& p = points[i % points.size()];
      GEOSCoordSeq_setXY_r(h_, seq, static_cast<unsigned>(i), p.x(), p.y());
    }
    GEOSGeometry* r = GEOSGeom_createLinearRing_r(h_, seq);
    if (r == nullptr) throw std::runtime_error("GEOS: " + error_);
    return r;
  }

  Geometry multipolygon(const std::vector<Footprint>& polygons) const {
    std::vector<GEOSGeometry*> parts;
    for (const Footprint& f : polygons) {
      if (f.outer.size() < 3) throw std::invalid_argument("a ring needs at least 3 points");
      std::vector<GEOSGeometry*> holes;
      for (const auto& h : f.holes) holes.push_back(ring(h));
      parts.push_back(GEOSGeom_createPolygon_r(h_, ring(f.outer), holes.data(),
                                               static_cast<unsigned>(holes.size())));
    }
    return own(GEOSGeom_createCollection_r(h_, GEOS_MULTIPOLYGON, parts.data(),
                                           static_cast<unsigned>(parts.size())));
  }

 private:
  static void onError(const char* message, void* user) {
    *static_cast<std::string*>(user) = message;
  }
  GEOSContextHandle_t h_;
  std::string error_;
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
double signedArea(const std::vector<Eigen::Vector2d>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) a += cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * a;
}

}  // namespace

std::string footprintProblem(const std::vector<Footprint>& polygons) {
  for (const Footprint& f : polygons) {
    if (f.outer.size() < 3) return "a ring has fewer than 3 distinct points";
    for (const auto& h : f.holes) {
      if (h.size() < 3) return "a hole has fewer than 3 distinct points";
    }
  }
  Geos geos;
  const Geos::Geometry g = geos.multipolygon(polygons);
  char* reason = nullptr;
  GEOSGeometry* location = nullptr;
  const char valid = GEOSisValidDetail_r(geos.handle(), g.get(), 0, &reason, &location);
  std::string out;
  if (valid == 0) {
    out = reason != nullptr ? reason : "invalid";
    if (location != nullptr) {
      double x = 0.0, y = 0.0;
      GEOSGeomGetX_r(geos.handle(), location, &x);
      GEOSGeomGetY_r(geos.handle(), location, &y);
      char at[96];
      std::snprintf(at, sizeof at, " at x = %.2f m, y = %.2f m", x, y);
      out += at;
    }
  } else if (valid != 1) {
    out = "GEOS cannot check it: " + geos.error();
  }
  if (reason != nullptr) GEOSFree_r(geos.handle(), reason);
  if (location != nullptr) GEOSGeom_destroy_r(geos.handle(), location);
  return out;
}

double footprintArea_m2(const std::vector<Footprint>& polygons) {
  double area = 0.0;
  for (const Footprint& f : polygons) {
    area += std::abs(signedArea(f.outer));
    for (const auto& h : f.holes) area -= std::abs(signedArea(h));
  }
  return area;
}

bool footprintContains(const std::vector<Footprint>& polygons, const Eigen::Vector2d& p) {
  const auto inRing = [&](const std::vector<Eigen::Vector2d>& ring) {
    bool in = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const Eigen::Vector2d& a = ring[i];
      const Eigen::Vector2d& b = ring[j];
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
        in = !in;
      }
    }
    return in;
  };
  for (const Footprint& f : polygons) {
    if (!inRing(f.outer)) continue;
    bool in_hole = false;
    for (const auto& h : f.holes) in_hole = in_hole || inRing(h);
    if (!in_hole) return true;
  }
  return false;
}

TriangleMesh extrudeFootprint(const std::vector<Footprint>& polygons, double base_m, double top_m) {
  TriangleMesh mesh;
  const auto vertex = [&](const Eigen::Vector2d& p, double z) {
    mesh.vertices_m.emplace_back(p.x(), p.y(), z);
    return static_cast<int>(mesh.vertices_m.size() - 1);
  };
  // Walls: each ring walked with the solid on its left (outer rings counter-clockwise, holes
  // clockwise), so each quad faces out of the solid.
  const auto walls = [&](std::vector<Eigen::Vector2d> ring, bool outer) {
    if ((signedArea(ring) > 0.0) != outer) std::reverse(ring.begin(), ring.end());
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Eigen::Vector2d& a = ring[i];
      const Eigen::Vector2d& b = ring[(i + 1) % ring.size()];
      const int a0 = vertex(a, base_m), b0 = vertex(b, base_m);
      const int b1 = vertex(b, top_m), a1 = vertex(a, top_m);
      mesh.triangles.emplace_back(a0, b0, b1);
      mesh.triangles.emplace_back(a0, b1, a1);
    }
  };
  for (const Footprint& f : polygons) {
    walls(f.outer, true);
    for (const auto& h : f.holes) walls(h, false);
  }
  // Caps: the triangles of GEOS's constrained Delaunay triangulation, top facing up.
  Geos geos;
  const Geos::Geometry g = geos.multipolygon(polygons);
  const Geos::Geometry tris =
      geos.own(GEOSConstrainedDelaunayTriangulation_r(geos.handle(), g.get()));
  const int n = GEOSGetNumGeometries_r(geos.handle(), tris.get());
  for (int i = 0; i < n; ++i) {
    const GEOSGeometry* t = GEOSGetGeometryN_r(geos.handle(), tris.get(), i);
    const GEOSGeometry* shell = GEOSGetExteriorRing_r(geos.handle(), t);
    const GEOSCoordSequence* seq = GEOSGeom_getCoordSeq_r(geos.handle(), shell);
    Eigen::Vector2d p[3];
    for (unsigned k = 0; k < 3; ++k) {
      GEOSCoordSeq_getXY_r(geos.handle(), seq, k, &p[k].x(), &p[k].y());
    }
    if (cross(p[1] - p[0], p[2] - p[0]) < 0.0) std::swap(p[1], p[2]);
    const int t0 = vertex(p[0], top_m), t1 = vertex(p[1], top_m), t2 = vertex(p[2], top_m);
    mesh.triangles.emplace_back(t0, t1, t2);
    const int b0 = vertex(p[0], base_m), b1 = vertex(p[1], base_m), b2 = vertex(p[2], base_m);
    mesh.triangles.emplace_back(b0, b2, b1);
  }
  return mesh;
}

}  // namespace uavsim::sim::geo
