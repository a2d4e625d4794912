#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "control/cascade_gains.h"
#include "control/vehicle_config.h"

namespace uavsim::control {

// The controller types behind control::Controller (control/controller.h, makeController).
enum class ControllerType {
  kCascade,  // CascadeController
  kMpc,      // MpcController: the linear MPC over the cascade's attitude and rate loops
  kIndi,     // IndiController: incremental nonlinear dynamic inversion with the cascade's gains
};

// The presets a scenario may name (controller.preset).
enum class ControllerPreset { kCascade, kPaperPid, kMpc, kIndi };

// One preset: its name in files, the controller type it flies and the gains it starts from (the
// scenario's controller keys then override them), for the vehicle it is designed for.
struct ControllerPresetInfo {
  std::string_view name;
  ControllerPreset preset;
  ControllerType type;
  CascadeGains (*gains)(const VehicleConfig& vehicle);
};

// Every preset, in the order of ControllerPreset: the loader reads the names from here, the key
// table lists them, and the flight builds the controller of its type.
inline constexpr ControllerPresetInfo kControllerPresets[] = {
    {"cascade", ControllerPreset::kCascade, ControllerType::kCascade, cascadePreset},
    {"paper_pid", ControllerPreset::kPaperPid, ControllerType::kCascade, paperPidPreset},
    {"mpc", ControllerPreset::kMpc, ControllerType::kMpc, cascadePreset},
    {"indi", ControllerPreset::kIndi, ControllerType::kIndi, cascadePreset},
};

constexpr const ControllerPresetInfo& controllerPreset(ControllerPreset preset) {
  for (const ControllerPresetInfo& p : kControllerPresets) {
    if (p.preset == preset) return p;
  }
  throw std::invalid_argument("controllerPreset: a preset without a row");
}

// controller.preset's names, for the loader's choice.
inline constexpr auto kControllerPresetNames = [] {
  std::array<std::pair<std::string_view, ControllerPreset>, std::size(kControllerPresets)> out{};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {kControllerPresets[i].name, kControllerPresets[i].preset};
  }
  return out;
}();

}  // namespace uavsim::control
