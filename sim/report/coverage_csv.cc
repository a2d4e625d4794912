#include "sim/report/coverage_csv.h"

#include <cstdio>

#include "sim/report/clearance_csv.h"

namespace uavsim::sim {

std::string coverageCsv(const FlightResult& r) {
  std::string out = "sample,target,class,x,y,z,seen,best_gsd_mm,time_s\n";
  if (!r.inspection) return out;
  char numbers[192];
  for (std::size_t i = 0; i < r.coverage.size(); ++i) {
    const CoverageRow& row = r.coverage[i];
    const TargetCoverage& target = r.inspection->per_target.at(row.target);
    if (row.seen) {
      std::snprintf(numbers, sizeof numbers, "%.10g,%.10g,%.10g,1,%.6g,%.10g\n", row.p_W.x(),
                    row.p_W.y(), row.p_W.z(), row.best_gsd_mm, row.time_s);
    } else {
      std::snprintf(numbers, sizeof numbers, "%.10g,%.10g,%.10g,0,,\n", row.p_W.x(), row.p_W.y(),
                    row.p_W.z());
    }
    out += std::to_string(i) + "," + csvField(target.name) + "," + csvField(target.class_name) +
           "," + numbers;
  }
  return out;
}

}  // namespace uavsim::sim
