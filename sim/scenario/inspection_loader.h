#pragma once

#include "sim/scenario/scenario.h"
#include "sim/scenario/yaml_reader.h"

namespace uavsim::sim {

// The camera payload and the inspection's criteria of a scenario file (`s`: its top-level map):
// vehicle.payload.camera (none when absent) and the `inspection` block, which needs a camera.
void readInspection(const MapReader& s, Scenario& sc);

// The inspection's cost, known before a frame is taken: the world's samples and the sample views
// of the flight (samples x rate_hz x sim.max_time), against InputLimits (--allow-large lifts).
void checkInspectionCost(const MapReader& s, const Scenario& sc);

}  // namespace uavsim::sim
