#include "sim/geo/local_frame.h"

#include <geodesic.h>
#include <proj.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace uavsim::sim::geo {

std::string localFrameCrs(LatLon origin) {
  char text[256];
  std::snprintf(text, sizeof text,
                "+proj=tmerc +lat_0=%.9f +lon_0=%.9f +k=1 +x_0=0 +y_0=0 +ellps=WGS84 +units=m "
                "+no_defs",
                origin.lat_deg, origin.lon_deg);
  return text;
}

struct LocalFrame::Impl {
  PJ_CONTEXT* context = nullptr;
  PJ* projection = nullptr;
  ~Impl() {
    if (projection != nullptr) proj_destroy(projection);
    if (context != nullptr) proj_context_destroy(context);
  }
};

LocalFrame::LocalFrame(LatLon origin, double origin_alt_m)
    : impl_(std::make_unique<Impl>()),
      origin_(origin),
      origin_alt_m_(origin_alt_m),
      crs_(localFrameCrs(origin)) {
  // A context of its own: PROJ's default context is not for use from several threads.
  impl_->context = proj_context_create();
  proj_log_level(impl_->context, PJ_LOG_NONE);
  impl_->projection = proj_create(impl_->context, crs_.c_str());
  if (impl_->projection == nullptr) {
    throw std::invalid_argument("PROJ cannot make the local frame '" + crs_ + "'");
  }
}

LocalFrame::~LocalFrame() = default;

Eigen::Vector2d LocalFrame::toLocal(LatLon p) const {
  PJ_COORD c = proj_coord(proj_torad(p.lon_deg), proj_torad(p.lat_deg), 0.0, 0.0);
  c = proj_trans(impl_->projection, PJ_FWD, c);
  return {c.enu.e, c.enu.n};
}

LatLon LocalFrame::toGeodetic(const Eigen::Vector2d& xy_m) const {
  PJ_COORD c = proj_coord(xy_m.x(), xy_m.y(), 0.0, 0.0);
  c = proj_trans(impl_->projection, PJ_INV, c);
  return {proj_todeg(c.lp.phi), proj_todeg(c.lp.lam)};
}

double geodesicDistance_m(LatLon a, LatLon b) {
  geod_geodesic g;
  geod_init(&g, 6378137.0, 1.0 / 298.257223563);
  double s12 = 0.0;
  geod_inverse(&g, a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, &s12, nullptr, nullptr);
  return s12;
}

}  // namespace uavsim::sim::geo
