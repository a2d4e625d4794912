#include "sim/scenario/inspection_loader.h"

#include <cmath>
#include <string>
#include <vector>

#include "sim/scenario/inspection_targets.h"

namespace uavsim::sim {
namespace {

constexpr std::int64_t kMaxPixels = 100000;  // along one side of the image

CameraParams readCamera(const MapReader& r) {
  CameraParams c;
  if (r.has("resolution")) {  // a pair of integers, each checked where it is written
    int* const sides[] = {&c.width_px, &c.height_px};
    for (const auto& [i, side] : readElements(r.source(), r.value("resolution"), 2)) {
      readNumber(r.source(), side, Bound::positive());
      *sides[i] = static_cast<int>(readInteger(r.source(), side, 1, kMaxPixels));
    }
  }
  c.hfov_deg = r.number("hfov_deg", c.hfov_deg, {0.0, 180.0, true, true, "a number in (0, 180)"});
  c.rate_hz = r.number("rate_hz", c.rate_hz, Bound::closed(0.001, 1000.0));
  c.exposure_s =
      r.number("exposure_s", c.exposure_s, {0.0, 1.0, true, false, "a number in (0, 1]"});
  c.mount = r.choice<CameraMount>(
      "mount", c.mount, {{"gimbal", CameraMount::kGimbal}, {"fixed", CameraMount::kFixed}});
  c.rpy_deg = r.vec3("rpy_deg", c.rpy_deg);
  const MapReader g = r.map("gimbal");
  if (g.has("pitch_limits_deg")) {
    const std::vector<double> limits = readNumbers(
        r.source(), g.value("pitch_limits_deg"),
        {c.gimbal.pitch_limits_deg[0], c.gimbal.pitch_limits_deg[1]}, Bound::closed(-90.0, 90.0));
    if (limits[0] > limits[1]) {
      g.fail(g.value("pitch_limits_deg"), "expected [lowest, highest] pitch, lowest first");
    }
    c.gimbal.pitch_limits_deg = {limits[0], limits[1]};
  }
  c.gimbal.rate_limit_dps = g.number("rate_limit_dps", c.gimbal.rate_limit_dps, Bound::positive());
  c.gimbal.point_at =
      g.choice<GimbalPointing>("point_at", c.gimbal.point_at,
                               {{"mission", GimbalPointing::kMission},
                                {"conductors", GimbalPointing::kConductors},
                                {"nearest_target", GimbalPointing::kNearestTarget},
                                {"along_track", GimbalPointing::kAlongTrack},
                                {"nearest_unseen", GimbalPointing::kNearestUnseen}});
  if (c.mount == CameraMount::kFixed && r.has("gimbal")) {
    r.fail(r.value("gimbal"), "a fixed camera has no gimbal: leave gimbal out, or mount: gimbal");
  }
  return c;
}

}  // namespace

void readInspection(const MapReader& s, Scenario& sc) {
  const MapReader vehicle = s.map("vehicle");
  const MapReader payload = vehicle.map("payload");
  if (payload.has("camera")) {
    const MapReader camera = payload.map("camera");
    sc.camera = readCamera(camera);
    if (sc.camera->rate_hz > sc.sim.physics_hz) {
      camera.fail(camera.value("rate_hz"),
                  "a camera takes at most one frame a physics step: "
                  "at most sim.physics_hz");
    }
  }
  const MapReader r = s.map("inspection");
  if (!sc.camera && s.has("inspection")) {
    r.fail(s.value("inspection"),
           "inspection scores a camera's frames: add vehicle.payload.camera, or leave "
           "inspection out");
  }
  InspectionCriteria& c = sc.inspection;
  c.gsd_mm = r.number("gsd_mm", c.gsd_mm, Bound::positive());
  c.max_incidence_deg =
      r.number("max_incidence_deg", c.max_incidence_deg, {0.0, 90.0, false, false, "[0, 90]"});
  c.max_blur_px = r.number("max_blur_px", c.max_blur_px, Bound::positive());
}

void checkInspectionCost(const MapReader& s, const Scenario& sc) {
  if (!sc.camera || s.source().options.allow_large) return;
  const YamlValue at = s.map("vehicle").map("payload").value("camera");
  const double samples = inspectionSampleEstimate(sc.world);
  if (samples > static_cast<double>(InputLimits::kMaxInspectionSamples)) {
    failAt(s.source(), at,
           "the inspection targets of world '" + sc.world.file + "' would take " +
               formatCount(samples) + " surface samples, above the limit of " +
               formatCount(static_cast<double>(InputLimits::kMaxInspectionSamples)) +
               "; mark fewer objects `inspect: true` (--allow-large lifts this)");
  }
  const double views = samples * std::ceil(sc.camera->rate_hz * sc.sim.max_time_s);
  if (views > static_cast<double>(InputLimits::kMaxInspectionViews)) {
    failAt(s.source(), at,
           "samples x rate_hz x sim.max_time is " + formatCount(views) +
               " sample views in one flight, above the limit of " +
               formatCount(static_cast<double>(InputLimits::kMaxInspectionViews)) +
               "; a lower rate_hz or a shorter flight (--allow-large lifts this)");
  }
}

}  // namespace uavsim::sim
