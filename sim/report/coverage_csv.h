#pragma once

#include <string>

#include "sim/flight/flight_result.h"

namespace uavsim::sim {

// coverage.csv of a run with a camera: `sample,target,class,x,y,z,seen,best_gsd_mm,time_s`, one
// row per target sample (docs/inspection.md), its best frame's GSD and time (empty when unseen).
std::string coverageCsv(const FlightResult& result);

}  // namespace uavsim::sim
