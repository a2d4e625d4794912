#include "sim/report/clearance_csv.h"

#include <cstdio>

namespace uavsim::sim {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string clearanceCsv(const FlightResult& r) {
  std::string out = "name,class,min_m,time_s,x,y,z\n";
  char numbers[160];
  for (const ObjectClearance& c : r.clearance_per_object) {
    std::snprintf(numbers, sizeof numbers, "%.10g,%.10g,%.10g,%.10g,%.10g\n", c.min_m, c.time_s,
                  c.p_W.x(), c.p_W.y(), c.p_W.z());
    out += csvField(c.name) + "," + csvField(c.object_class) + "," + numbers;
  }
  return out;
}

}  // namespace uavsim::sim
