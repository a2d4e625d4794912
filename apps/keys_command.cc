#include "apps/keys_command.h"

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/report/version.h"
#include "sim/scenario/key_tables.h"

namespace uavsim::apps {

int keysCommand(const std::string& prefix, bool json) {
  using sim::KeySection;
  using sim::KeySpec;
  const auto str = [](std::string_view s) { return std::string(s); };
  nlohmann::ordered_json sections = nlohmann::ordered_json::array();
  for (const KeySection& section : sim::keySections()) {
    nlohmann::ordered_json keys = nlohmann::ordered_json::array();
    for (const KeySpec& k : section.keys) {
      const std::string path = str(section.path) + "." + str(k.name);
      // "sim.log_hz" names scenario.sim.log_hz, as --set does.
      const std::string below_file = path.substr(path.find('.') + 1);
      if (path.rfind(prefix, 0) != 0 && below_file.rfind(prefix, 0) != 0) continue;
      if (json) {
        keys.push_back({{"name", k.name},
                        {"type", sim::keyTypeName(k.type)},
                        {"unit", k.unit},
                        {"default", k.default_value},
                        {"limits", k.limits},
                        {"description", k.description},
                        {"required", k.required},
                        {"only_when", k.only_when},
                        {"required_unless", k.required_unless}});
        continue;
      }
      std::cout << path << "  " << sim::keyTypeName(k.type);
      if (!k.unit.empty()) std::cout << ", " << k.unit;
      if (k.required) std::cout << ", required";
      if (!k.required_unless.empty()) std::cout << ", required without " << k.required_unless;
      if (!k.only_when.empty()) std::cout << " (only with " << k.only_when << ")";
      if (!k.default_value.empty()) std::cout << ", default " << k.default_value;
      if (!k.limits.empty()) std::cout << ", " << k.limits;
      if (!k.description.empty()) std::cout << ": " << k.description;
      std::cout << "\n";
    }
    if (json && !keys.empty()) {
      sections.push_back({{"path", section.path},
                          {"title", section.title},
                          {"exactly_one_of", section.exactly_one_of},
                          {"keys", std::move(keys)}});
    }
  }
  if (json) {
    const nlohmann::ordered_json out = {{"uavsim", version()}, {"sections", std::move(sections)}};
    std::cout << out.dump(1) << "\n";
  }
  return 0;
}

}  // namespace uavsim::apps
