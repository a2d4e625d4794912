#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

namespace uavsim::sim::geo {

// A geodetic position: WGS 84 latitude and longitude in degrees, height in metres.
struct LatLon {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

// The world frame of an imported world: a transverse Mercator projection of WGS 84 centred on the
// origin (scale 1 on its meridian), x east and y north in metres from the origin, z up in metres
// above origin.alt_m. Within 100 km of the origin its scale differs from 1 by at most 1.3e-4, so
// distances and areas on the ground are those of the ellipsoid to that fraction; and unlike a
// tangent plane (PROJ's topocentric ENU) the ground stays flat, so a world 80 km long needs no
// curvature correction. PROJ does both directions.
class LocalFrame {
 public:
  // Throws std::invalid_argument for an origin PROJ cannot take.
  LocalFrame(LatLon origin, double origin_alt_m);
  ~LocalFrame();
  LocalFrame(const LocalFrame&) = delete;
  LocalFrame& operator=(const LocalFrame&) = delete;

  // x east, y north (metres); z = height - origin_alt_m.
  Eigen::Vector2d toLocal(LatLon p) const;
  LatLon toGeodetic(const Eigen::Vector2d& xy_m) const;

  LatLon origin() const { return origin_; }
  double originAlt_m() const { return origin_alt_m_; }
  // The PROJ string of the projection (the world's geo.crs).
  const std::string& crs() const { return crs_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  LatLon origin_;
  double origin_alt_m_;
  std::string crs_;
};

// The PROJ string of the local frame at `origin`.
std::string localFrameCrs(LatLon origin);

// The distance between two points on the WGS 84 ellipsoid (PROJ's geodesic, Karney 2013).
double geodesicDistance_m(LatLon a, LatLon b);

}  // namespace uavsim::sim::geo
