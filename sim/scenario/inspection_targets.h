#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/model/world.h"
#include "sim/sensors/camera_model.h"

namespace uavsim::sim {

// What an inspection flight is sent to see (docs/inspection.md): its targets and points sampled
// on their surfaces, which the camera's frames are scored on.
//
// The targets: when any object of the world says `inspect: true`, exactly those; otherwise every
// power line span and every object of class tower or line that does not say `inspect: false`.
// Surfaces are sampled uniformly by area (kInspectionSamplesPerM2), conductors along their
// length (kConductorSampleSpacing_m, on the axis), leaving out points at or under the ground
// (faces resting on it).
inline constexpr double kInspectionSamplesPerM2 = 4.0;     // 0.5 m apart on average
inline constexpr double kConductorSampleSpacing_m = 0.25;  // 4 a metre of conductor

struct InspectionTarget {
  std::string name;
  std::string class_name;  // "line" for a power line span
  std::size_t first = 0;   // its samples: [first, first + count) of InspectionSamples::samples
  std::size_t count = 0;
};

struct InspectionSample {
  SurfacePoint point;
  int target = 0;
};

struct InspectionSamples {
  std::vector<InspectionTarget> targets;
  std::vector<InspectionSample> samples;
};

// The world objects and power lines that are targets, by the rule above.
struct InspectionTargetSet {
  std::vector<std::size_t> objects;      // indices into World::objects
  std::vector<std::size_t> power_lines;  // indices into World::power_lines
};
InspectionTargetSet inspectionTargets(const World& world);

// How many samples sampleInspectionTargets draws (before those under the ground are left out):
// known from the shapes' areas and the conductors' lengths without drawing one.
double inspectionSampleEstimate(const World& world);

// The samples, drawn with `seed` (streams::kInspection of a fixed run seed, so every run in one
// world scores the same points).
InspectionSamples sampleInspectionTargets(const World& world, std::uint64_t seed);

}  // namespace uavsim::sim
