// Strict loading of scenario and world files (SCENARIO_FORMAT.md).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <set>
#include <span>
#include <sstream>

#include "control/cascade_gains.h"
#include "control/gravity.h"
#include "core/require.h"
#include "sim/physics/battery.h"
#include "sim/scenario/input_limits.h"
#include "sim/scenario/inspection_loader.h"
#include "sim/scenario/line_stretch.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/mesh_loader.h"
#include "sim/scenario/mission_keys.h"
#include "sim/scenario/patrol_laps.h"
#include "sim/scenario/scenario.h"
#include "sim/scenario/sortie_plan.h"
#include "sim/scenario/yaml_reader.h"
#include "sim/sensors/range_sensor.h"

namespace uavsim::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string fmt(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

// A loop's gains and limits, checked by control::validate() (readController relocates its
// error): >= 0, 0 switching the term off (an integral limit of 0, as the cascade preset's attitude
// loop has, is no integral).
void readLoop(const MapReader& parent, std::string_view key, control::LoopGains& gains) {
  const MapReader r = parent.map(key);
  const Bound gain = Bound::nonNegative().checkedByLibrary();
  gains.kp = r.vec3("kp", gains.kp, gain);
  gains.ki = r.vec3("ki", gains.ki, gain);
  gains.kd = r.vec3("kd", gains.kd, gain);
  gains.integral_limit = r.vec3("integral_limit", gains.integral_limit, gain);
  gains.output_limit = r.vec3("output_limit", gains.output_limit, gain);
  // .inf: the PID's unfiltered backward difference (control/pid_options.h).
  gains.derivative_cutoff_hz = r.number("derivative_cutoff_hz", gains.derivative_cutoff_hz,
                                        Bound::positive().allowingInfinity().checkedByLibrary());
}

// A value its library refuses (InvalidValue, core/require.h), relocated to the key
// below `r` that set it: the library's name for it ("attitude.integral_limit[0]") is the dotted
// key path below `r`, with an element's index at the end. A name that is no key of the file (a
// preset's value, or a field the file spells otherwise) is reported at `r`'s map.
[[noreturn]] void relocate(const MapReader& r, const InvalidValue& e, std::string_view name) {
  const std::string what = "expected " + e.expected() + ", got " + e.value();
  const std::size_t dot = name.find('.');
  const std::string_view head = name.substr(0, std::min(dot, name.find('[')));
  if (dot != std::string_view::npos && r.has(head) && r.value(head).node.IsMap()) {
    relocate(r.map(head), e, name.substr(dot + 1));
  }
  if (dot == std::string_view::npos && r.has(head)) {
    const YamlValue at = r.value(head);
    const std::string_view index = name.substr(head.size());  // "[i]" or nothing
    if (at.node.IsSequence() && index.size() > 2) {
      const std::string i(index.substr(1, index.size() - 2));
      r.fail({at.node[std::stoul(i)], at.path + "." + i}, what);
    }
    r.fail(at, what);
  }
  r.fail({r.node(), r.path()}, std::string(name) + ": " + what);
}

// The key a library's field is read from: its name without the unit ("safety_radius_m" is
// avoidance.safety_radius).
std::string keyOfField(std::string_view name) {
  for (const std::string_view unit : {"_mps2", "_mps", "_rad", "_m", "_s"}) {
    if (name.ends_with(unit)) return std::string(name.substr(0, name.size() - unit.size()));
  }
  return std::string(name);
}

// vehicle.aero: the model and the rotor-aerodynamic coefficients (docs/vehicle.md).
RotorAeroParams readAero(const MapReader& vehicle, RotorAeroParams a) {
  const MapReader r = vehicle.map("aero");
  a.model = r.choice("model", a.model,
                     {{"full", AeroModel::kFull}, {"body_drag_only", AeroModel::kBodyDragOnly}});
  a.rotor_drag_kg_per_rad = r.number("rotor_drag", a.rotor_drag_kg_per_rad, Bound::nonNegative());
  a.induced_inflow_kg_per_rad =
      r.number("induced_inflow", a.induced_inflow_kg_per_rad, Bound::nonNegative());
  a.translational_lift_kg_per_m =
      r.number("translational_lift", a.translational_lift_kg_per_m, Bound::nonNegative());
  a.flapping_kgm_per_rad = r.number("flapping", a.flapping_kgm_per_rad, Bound::nonNegative());
  return a;
}

// vehicle.battery: none, or the pack's fields over the preset's (docs/vehicle.md).
std::optional<BatteryParams> readBattery(const MapReader& vehicle,
                                         std::optional<BatteryParams> preset) {
  if (vehicle.has("battery") && vehicle.value("battery").node.IsScalar()) {
    if (vehicle.string("battery", "") != "none") {
      vehicle.fail(vehicle.value("battery"), "expected none or a map of battery fields");
    }
    return std::nullopt;
  }
  if (!vehicle.has("battery") && !preset) return std::nullopt;
  const MapReader r = vehicle.map("battery");
  BatteryParams b = preset.value_or(BatteryParams{});
  const Bound fraction{0.0, 1.0, true, true, "a fraction in (0, 1)"};
  const Bound efficiency{0.0, 1.0, true, false, "an efficiency in (0, 1]"};
  b.cells = static_cast<int>(r.integer("cells", b.cells, 1, 100));
  b.capacity_Ah = r.number("capacity_mah", 1000.0 * b.capacity_Ah, Bound::positive()) / 1000.0;
  b.internal_resistance_ohm =
      r.number("internal_resistance", b.internal_resistance_ohm, Bound::nonNegative());
  b.cutoff_cell_V = r.number("cutoff_cell_voltage", b.cutoff_cell_V, Bound::positive());
  b.full_cell_V = r.number("full_cell_voltage", b.full_cell_V, Bound::positive());
  b.exp_cell_V = r.number("exp_cell_voltage", b.exp_cell_V, Bound::positive());
  b.exp_capacity_fraction = r.number("exp_capacity_fraction", b.exp_capacity_fraction, fraction);
  b.nominal_cell_V = r.number("nominal_cell_voltage", b.nominal_cell_V, Bound::positive());
  b.nominal_capacity_fraction =
      r.number("nominal_capacity_fraction", b.nominal_capacity_fraction, fraction);
  b.rated_current_A = r.number("rated_current", b.rated_current_A, Bound::positive());
  b.motor_efficiency = r.number("motor_efficiency", b.motor_efficiency, efficiency);
  b.esc_efficiency = r.number("esc_efficiency", b.esc_efficiency, efficiency);
  try {
    Battery check(b);
  } catch (const std::invalid_argument& e) {
    r.fail(vehicle.value("battery"), e.what());
  }
  return b;
}

// The fields of a vehicle map (a scenario's `vehicle`, or a preset file's) over `v`.
VehicleParams readVehicleFields(const MapReader& r, VehicleParams v) {
  v.mass_kg = r.number("mass", v.mass_kg, Bound::positive());
  v.arm_length_m = r.number("arm_length", v.arm_length_m, Bound::positive());
  v.inertia_diag_kgm2 = r.vec3("inertia", v.inertia_diag_kgm2, Bound::positive());
  const Eigen::Vector3d& J = v.inertia_diag_kgm2;
  if (J.x() + J.y() < J.z() || J.y() + J.z() < J.x() || J.x() + J.z() < J.y()) {
    r.fail(r.value("inertia"),
           "principal moments of inertia must satisfy the triangle inequality "
           "(each at most the sum of the other two), got " +
               fmt(J));
  }
  v.kf_N_per_radps2 = r.number("kf", v.kf_N_per_radps2, Bound::positive());
  v.km_Nm_per_radps2 = r.number("km", v.km_Nm_per_radps2, Bound::positive());
  if (r.has("motor_tau")) {
    const YamlValue tau = r.value("motor_tau");
    if (tau.node.IsSequence() || isSetIndexMap(tau)) {
      const std::vector<double> t =
          readNumbers(r.source(), tau, {v.motor_tau_up_s, v.motor_tau_down_s}, Bound::positive());
      v.motor_tau_up_s = t[0];
      v.motor_tau_down_s = t[1];
    } else {
      v.motor_tau_up_s = v.motor_tau_down_s = readNumber(
          r.source(), tau,
          {0.0, 1e300, true, false, "a positive time constant (s) or [spin_up, spin_down]"});
    }
  }
  v.max_rotor_thrust_N = r.number("max_rotor_thrust", v.max_rotor_thrust_N, Bound::positive());
  v.min_rotor_thrust_N = r.number("min_rotor_thrust", v.min_rotor_thrust_N, Bound::nonNegative());
  if (v.min_rotor_thrust_N >= v.max_rotor_thrust_N) {
    r.fail(r.has("min_rotor_thrust") ? r.value("min_rotor_thrust") : r.value("max_rotor_thrust"),
           "min_rotor_thrust must be below max_rotor_thrust");
  }
  const double weight_N = v.mass_kg * control::kStandardGravity_mps2;
  if (4.0 * v.max_rotor_thrust_N <= weight_N) {
    std::ostringstream m;
    m << "the vehicle cannot hover: 4 x max_rotor_thrust = " << 4.0 * v.max_rotor_thrust_N
      << " N is not above its weight " << weight_N << " N";
    r.fail(r.has("max_rotor_thrust") ? r.value("max_rotor_thrust") : r.value("mass"), m.str());
  }
  if (4.0 * v.min_rotor_thrust_N >= weight_N) {
    r.fail(r.value("min_rotor_thrust"), "idle thrust of the four rotors exceeds the weight");
  }
  v.drag_N_per_mps2 = r.vec3("drag", v.drag_N_per_mps2, Bound::nonNegative());
  v.collision_radius_m = r.number("collision_radius", v.collision_radius_m, Bound::positive());
  v.avionics_power_W = r.number("avionics_power", v.avionics_power_W, Bound::nonNegative());
  v.rotor_radius_m = r.number("rotor_radius", v.rotor_radius_m, Bound::nonNegative());
  v.rotor_inertia_kgm2 = r.number("rotor_inertia", v.rotor_inertia_kgm2, Bound::nonNegative());
  v.aero = readAero(r, v.aero);
  v.battery = readBattery(r, v.battery);
  return v;
}

bool isPresetFile(const std::string& preset) {
  const auto endsWith = [&](std::string_view end) {
    return preset.size() > end.size() &&
           preset.compare(preset.size() - end.size(), end.size(), end) == 0;
  };
  return endsWith(".yaml") || endsWith(".yml");
}

// The keys a preset file gives when it starts from no named preset: every parameter the
// airframe has (the battery's per-cell curve and efficiencies keep their LiPo defaults).
constexpr std::string_view kPresetFileKeys[] = {"mass",
                                                "arm_length",
                                                "inertia",
                                                "kf",
                                                "km",
                                                "motor_tau",
                                                "max_rotor_thrust",
                                                "drag",
                                                "collision_radius",
                                                "rotor_radius",
                                                "rotor_inertia",
                                                "avionics_power",
                                                "aero",
                                                "battery"};
constexpr std::string_view kPresetFileAeroKeys[] = {"rotor_drag", "induced_inflow",
                                                    "translational_lift", "flapping"};
constexpr std::string_view kPresetFileBatteryKeys[] = {"cells", "capacity_mah",
                                                       "internal_resistance", "rated_current"};

// A user preset, `vehicle: {preset: FILE.yaml}` (docs/vehicle.md "A preset file"): the file's
// `vehicle:` map, read with the scenario's vehicle keys, either over a named preset it names
// or giving every parameter.
VehicleParams readPresetFile(const MapReader& scenario_vehicle, const std::string& preset) {
  YamlSource source{resolveRelative(scenario_vehicle.source().file, preset),
                    {},
                    scenario_vehicle.source().options};
  YAML::Node root;
  try {
    root = loadYamlFile(source.file, source.options);
  } catch (const LoadError& e) {
    scenario_vehicle.fail(scenario_vehicle.value("preset"),
                          "cannot read the vehicle preset file: " + std::string(e.what()));
  }
  const YAML::Node node = topSection(root, source, "vehicle");
  const YamlValue at{node, "vehicle"};
  if (!node.IsMap()) failAt(source, at, "expected a map of vehicle keys");
  const MapReader r(node, "scenario.vehicle", source);
  VehicleParams v;
  if (r.has("preset")) {
    const std::string base = r.string("preset", "");
    if (isPresetFile(base)) {
      r.fail(r.value("preset"), "a preset file starts from a named preset, not another file");
    }
    try {
      v = vehiclePreset(base);
    } catch (const std::invalid_argument& e) {
      r.fail(r.value("preset"), e.what());
    }
  } else {
    const auto require = [&](const MapReader& m, const YamlValue& where,
                             std::span<const std::string_view> keys, const std::string& what) {
      for (std::string_view key : keys) {
        if (!m.has(key)) {
          failAt(source, where,
                 "missing '" + std::string(key) +
                     "': a preset file without `preset:` (a named "
                     "preset to start from) gives every " +
                     what);
        }
      }
    };
    require(r, at, kPresetFileKeys, "vehicle parameter");
    require(r.map("aero"), r.value("aero"), kPresetFileAeroKeys, "rotor coefficient in aero");
    if (r.value("battery").node.IsMap()) {
      require(r.map("battery"), r.value("battery"), kPresetFileBatteryKeys, "pack key in battery");
    }
  }
  v = readVehicleFields(r, v);
  v.preset = preset;
  return v;
}

// The vehicle, and in `design` the preset it starts from: the default gains are the preset's
// (docs/control.md "Gains from the vehicle"), so a field written over it, or varied by a batch,
// is flown with the preset's controller as a real airframe's deviation would be.
VehicleParams readVehicle(const MapReader& s, VehicleParams& design) {
  const MapReader r = s.map("vehicle");
  const std::string preset = r.string("preset", "f450");
  VehicleParams v;
  if (isPresetFile(preset)) {
    v = readPresetFile(r, preset);
  } else {
    try {
      v = vehiclePreset(preset);
    } catch (const std::invalid_argument& e) {
      r.fail(r.value("preset"), e.what());
    }
  }
  design = v;
  v = readVehicleFields(r, v);
  v.preset = preset;
  return v;
}

void checkInWorld(const MapReader& r, const YamlValue& at, const Eigen::Vector3d& p_W,
                  const World& world, const VehicleParams& vehicle) {
  static const char* kAxis[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    std::ostringstream m;
    if (p_W[i] < world.bounds.min_W[i]) {
      m << fmt(p_W) << " is outside the world bounds: " << kAxis[i] << " = " << p_W[i]
        << " is below bounds.min " << kAxis[i] << " = " << world.bounds.min_W[i] << " ("
        << world.file << ")";
    } else if (p_W[i] > world.bounds.max_W[i]) {
      m << fmt(p_W) << " is outside the world bounds: " << kAxis[i] << " = " << p_W[i]
        << " is above bounds.max " << kAxis[i] << " = " << world.bounds.max_W[i] << " ("
        << world.file << ")";
    }
    if (!m.str().empty()) r.fail(at, m.str());
  }
  if (world.ground_height_m && p_W.z() - *world.ground_height_m < vehicle.collision_radius_m) {
    std::ostringstream m;
    m << fmt(p_W) << " is " << p_W.z() - *world.ground_height_m
      << " m above the ground; the vehicle's collision sphere (radius "
      << vehicle.collision_radius_m << " m) would touch it";
    r.fail(at, m.str());
  }
}
void checkInWorld(const MapReader& r, std::string_view key, const Eigen::Vector3d& p_W,
                  const World& world, const VehicleParams& vehicle) {
  checkInWorld(r, r.value(key), p_W, world, vehicle);
}

MapReader missionReader(const MapReader& s) { return s.map("mission"); }

// A waypoints or patrol mission's points, patrol's laps, return_home_pct and the initial state.
// A waypoint's tolerance is left unset here (NaN) and defaults to success.goal_tolerance.
void readRouteAndInitial(const MapReader& r, const MapReader& s, const World& world,
                         const VehicleParams& vehicle, Mission& m, MissionKeys& keys) {
  constexpr double kDeg = 3.141592653589793 / 180.0;
  const bool routed = m.type == MissionType::kWaypoints || m.type == MissionType::kPatrol;
  if (routed) {
    if (!r.has("waypoints")) r.fail(s.value("mission"), "missing required key 'waypoints'");
    const std::vector<YamlValue> points = r.sequence("waypoints");
    if (points.empty())
      r.fail(r.value("waypoints"), "expected at least one waypoint {p: [x, y, z]}");
    if (points.size() > static_cast<std::size_t>(InputLimits::kMaxWaypoints)) {
      r.fail(r.value("waypoints"), std::to_string(points.size()) + " waypoints: at most " +
                                       std::to_string(InputLimits::kMaxWaypoints) +
                                       " (each leg is a plan)");
    }
    for (const YamlValue& v : points) {
      const MapReader w(v.node, v.path, r.source());
      Waypoint p;
      p.p_W = w.requiredVec3("p");
      checkInWorld(w, "p", p.p_W, world, vehicle);
      if (w.has("yaw_deg")) {
        p.yaw_rad = kDeg * w.number("yaw_deg", 0.0, Bound::closed(-360.0, 360.0));
      }
      if (w.has("speed_mps")) p.speed_mps = w.number("speed_mps", 1.0, Bound::positive());
      p.dwell_s = w.number("dwell_s", 0.0, Bound::nonNegative());
      p.tolerance_m = w.number("tolerance_m", std::nan(""), Bound::positive());
      keys.waypoints.push_back(w.where("p"));
      m.waypoints.push_back(p);
    }
    m.goal_W = m.type == MissionType::kPatrol ? m.start_W : m.waypoints.back().p_W;
  }
  if (r.has("repeat")) {
    const YamlValue v = r.value("repeat");
    if (v.node.IsScalar() && v.node.Scalar() == "until_reserve") {
      m.until_reserve = true;
      if (!vehicle.battery) r.fail(v, "until_reserve needs a battery (vehicle.battery is none)");
    } else {
      m.repeat = static_cast<int>(r.integer("repeat", 1, 1, InputLimits::kMaxPatrolLaps));
    }
  }
  if (r.has("return_home_pct")) {
    m.return_home_pct =
        r.number("return_home_pct", 30.0, {0.0, 100.0, true, true, "a percentage in (0, 100)"});
    if (!vehicle.battery) {
      r.fail(r.value("return_home_pct"), "needs a battery (vehicle.battery is none)");
    }
    if (m.type == MissionType::kLand) {
      r.fail(r.value("return_home_pct"),
             "not read for mission type land (the landing is the "
             "way down; a return home would abandon it mid-air)");
    }
  } else if (m.until_reserve) {
    m.return_home_pct = kDefaultReservePct;
  }
  const MapReader init = r.map("initial");
  m.initial.v_W = init.vec3("velocity", m.initial.v_W);
  m.initial.rpy_rad =
      kDeg * init.vec3("rpy_deg", Eigen::Vector3d::Zero(), Bound::closed(-180.0, 180.0));
  m.initial.omega_B = kDeg * init.vec3("rates", Eigen::Vector3d::Zero());
}

Mission readMission(const MapReader& s, const World& world, const VehicleParams& vehicle,
                    MissionKeys& keys) {
  const MapReader r = missionReader(s);
  s.required("mission");
  Mission m;
  if (!r.has("type")) r.fail(s.value("mission"), "missing required key 'type'");
  m.type = r.choice<MissionType>("type", MissionType::kGoto,
                                 {{"goto", MissionType::kGoto},
                                  {"inspect_line", MissionType::kInspectLine},
                                  {"land", MissionType::kLand},
                                  {"waypoints", MissionType::kWaypoints},
                                  {"patrol", MissionType::kPatrol},
                                  {"inspect_tower", MissionType::kInspectTower}});
  m.start_W = r.requiredVec3("start");
  checkInWorld(r, "start", m.start_W, world, vehicle);
  const auto onlyFor = [&](std::string_view key, MissionType type, const char* type_name) {
    if (r.has(key) && m.type != type) {
      r.fail(r.value(key), "only read for mission type " + std::string(type_name));
    }
  };
  onlyFor("goal", MissionType::kGoto, "goto");
  if (r.has("standoff") && m.type != MissionType::kInspectLine &&
      m.type != MissionType::kInspectTower) {
    r.fail(r.value("standoff"), "only read for mission types inspect_line and inspect_tower");
  }
  onlyFor("tower", MissionType::kInspectTower, "inspect_tower");
  for (const char* key : {"line", "height_offset", "circuit", "from_tower", "to_tower",
                          "takeoff_points", "reserve_pct", "sortie"}) {
    onlyFor(key, MissionType::kInspectLine, "inspect_line");
  }
  onlyFor("pad", MissionType::kLand, "land");
  onlyFor("approach_height", MissionType::kLand, "land");
  onlyFor("descent_speed", MissionType::kLand, "land");
  onlyFor("repeat", MissionType::kPatrol, "patrol");
  const bool routed = m.type == MissionType::kWaypoints || m.type == MissionType::kPatrol;
  if (r.has("waypoints") && !routed) {
    r.fail(r.value("waypoints"), "only read for mission types waypoints and patrol");
  }
  readRouteAndInitial(r, s, world, vehicle, m, keys);
  switch (m.type) {
    case MissionType::kGoto:
      m.goal_W = r.requiredVec3("goal");
      checkInWorld(r, "goal", m.goal_W, world, vehicle);
      break;
    case MissionType::kInspectLine: {
      m.standoff_m = r.number("standoff", m.standoff_m, Bound::positive());
      m.height_offset_m = r.number("height_offset", m.height_offset_m);
      const bool stretch = r.has("circuit") || r.has("from_tower") || r.has("to_tower");
      if (stretch == r.has("line")) {
        r.fail(r.has("line") ? r.value("line") : s.value("mission"),
               "expected either 'line' (one span) or 'circuit' and/or 'from_tower' and "
               "'to_tower' (a stretch of spans)");
      }
      // Names of the world's lines and towers (the world's loader bounds their length).
      const auto name = [&](const char* key) {
        const std::string v = r.string(key, "");
        if (r.has(key) && v.empty()) r.fail(r.value(key), "expected a non-empty name");
        return v;
      };
      if (!stretch) {
        for (const char* key : {"takeoff_points", "reserve_pct", "sortie"}) {
          if (r.has(key)) r.fail(r.value(key), "only read with 'circuit' or 'from_tower'");
        }
        m.line = name("line");
        if (!world.findLine(m.line)) {
          r.fail(r.value("line"), "world '" + world.name + "' (" + world.file +
                                      ") has no power line named '" + m.line + "'");
        }
        break;
      }
      m.circuit = name("circuit");
      m.from_tower = name("from_tower");
      m.to_tower = name("to_tower");
      for (const YamlValue& v : r.sequence("takeoff_points")) {
        m.takeoff_points_W.push_back(readVec3(r.source(), v, Bound::any()));
        checkInWorld(r, v, m.takeoff_points_W.back(), world, vehicle);
      }
      if (r.has("takeoff_points") && m.takeoff_points_W.empty()) {
        r.fail(r.value("takeoff_points"), "expected at least one point [x, y, z]");
      }
      m.reserve_pct = r.number("reserve_pct", m.reserve_pct,
                               {0.0, 100.0, false, true, "a percentage in [0, 100)"});
      if (r.has("sortie")) {
        if (r.value("sortie").node.IsScalar() && r.value("sortie").node.Scalar() == "all") {
          m.all_sorties = true;
        } else {
          m.sortie = static_cast<int>(r.integer("sortie", 1, 1, 1000000));
        }
      }
      break;
    }
    case MissionType::kInspectTower: {
      m.standoff_m = r.number("standoff", m.standoff_m, Bound::positive());
      m.tower = r.requiredString("tower");
      std::string towers;  // for the message: the first ten
      bool found = false;
      int listed = 0;
      for (const WorldObject& o : world.objects) {
        if (o.object_class != ObjectClass::kTower) continue;
        found = found || o.name == m.tower;
        if (++listed <= 10) towers += (towers.empty() ? "its towers: " : ", ") + o.name;
        if (listed == 11) towers += ", ...";
      }
      if (!found) {
        r.fail(r.value("tower"),
               "world '" + world.name + "' (" + world.file + ") has no tower named '" + m.tower +
                   "' (" + (towers.empty() ? "it has no object of class tower" : towers) + ")");
      }
      break;
    }
    case MissionType::kWaypoints:
    case MissionType::kPatrol:
      break;
    case MissionType::kLand:
      m.pad = r.requiredString("pad");
      if (!world.findPad(m.pad)) {
        r.fail(r.value("pad"), "world '" + world.name + "' (" + world.file +
                                   ") has no landing pad named '" + m.pad + "'");
      }
      m.approach_height_m = r.number("approach_height", m.approach_height_m,
                                     {0.0, 1000.0, true, false, "a height in (0, 1000] metres"});
      m.descent_speed_mps = r.number("descent_speed", m.descent_speed_mps,
                                     {0.0, 5.0, true, false, "a speed in (0, 5] m/s"});
      break;
  }
  keys.start = r.where("start");
  keys.goal = r.where("goal");
  keys.line = r.where("line");
  keys.tower = r.where("tower");
  keys.standoff = r.has("standoff") ? r.where("standoff") : r.where("tower");
  keys.standoff_given = r.has("standoff");
  keys.circuit = r.where(r.has("circuit") || !r.has("from_tower") ? "circuit" : "from_tower");
  keys.pad = r.where("pad");
  keys.approach_height = r.where("approach_height");
  keys.approach_height_given = r.has("approach_height");
  return m;
}

PlannerParams readPlanner(const MapReader& s) {
  const MapReader r = s.map("planner");
  PlannerParams p;
  p.type = r.choice<PlannerType>("type", p.type, kPlannerTypeNames);
  p.resolution_m = r.number("resolution", p.resolution_m, Bound::positive());
  p.safety_radius_m = r.number("safety_radius", p.safety_radius_m, Bound::nonNegative());
  p.search = r.choice<planning::GridSearch>(
      "search", p.search,
      {{"jps", planning::GridSearch::kJumpPoint}, {"astar", planning::GridSearch::kAStar}});
  const MapReader a = r.map("astar");
  const int connectivity =
      static_cast<int>(a.integer("connectivity", static_cast<int>(p.astar.connectivity), 6, 26));
  if (connectivity != 6 && connectivity != 18 && connectivity != 26) {
    a.fail(a.value("connectivity"), "expected 6, 18 or 26");
  }
  p.astar.connectivity = static_cast<planning::Connectivity>(connectivity);
  // The search's cost is bounded like the grid's: a goal sealed off would be searched for
  // through every reachable cell (minutes and gigabytes at 2^27 cells).
  p.astar.max_expansions = s.source().options.allow_large ? 0 : InputLimits::kMaxAStarExpansions;
  p.astar.heuristic = a.choice<planning::Heuristic>(
      "heuristic", p.astar.heuristic,
      {{"octile", planning::Heuristic::kOctile}, {"euclidean", planning::Heuristic::kEuclidean}});
  const MapReader c = r.map("apf_aco");
  planning::AntColonyOptions& aco = p.apf_aco;
  aco.ants = c.libraryInteger("ants", aco.ants, 1, planning::AntColonyOptions::kMaxAnts);
  aco.iterations = static_cast<int>(c.integer("iterations", aco.iterations, 1, 1000000));
  aco.stall_iterations =
      static_cast<int>(c.integer("stall_iterations", aco.stall_iterations, 1, 1000000));
  aco.alpha = c.number("alpha", aco.alpha, Bound::nonNegative());
  aco.beta = c.number("beta", aco.beta, Bound::nonNegative());
  aco.gamma = c.number("gamma", aco.gamma, Bound::nonNegative());
  aco.rho = c.number("rho", aco.rho, {0.0, 1.0, true, false, "a number in (0, 1]"});
  aco.q = c.number("q", aco.q, Bound::positive());
  aco.omega = c.number("omega", aco.omega, Bound::nonNegative());
  aco.field.repulsion_radius_m =
      c.number("repulsion_radius", aco.field.repulsion_radius_m, Bound::positive());
  aco.field.heuristic =
      c.choice<planning::FieldHeuristic>("field_heuristic", aco.field.heuristic,
                                         {{"intent", planning::FieldHeuristic::kIntent},
                                          {"literal", planning::FieldHeuristic::kLiteral}});
  try {
    aco.validate();
  } catch (const InvalidValue& e) {
    relocate(c, e, e.name());
  }
  const MapReader o = r.map("ompl");
  SamplingOptions& so = p.ompl;
  // A sampling planner stops at its time limit or its iterations, whichever comes first, and
  // iterations may be 0 (none): the time limit is what bounds a plan.
  so.time_limit_s =
      o.number("time_limit", so.time_limit_s,
               {0.0, InputLimits::kMaxSamplingTime_s, true, false, "a time in (0, 3600] s"});
  so.iterations = o.integer("iterations", so.iterations, 0, 1000000000);
  so.range_m = o.number("range", so.range_m, Bound::nonNegative());
  so.goal_bias =
      o.number("goal_bias", so.goal_bias, {0.0, 1.0, false, false, "a number in [0, 1]"});
  so.objective =
      o.choice<SamplingObjective>("objective", so.objective,
                                  {{"length", SamplingObjective::kLength},
                                   {"length_clearance", SamplingObjective::kLengthClearance}});
  so.clearance_weight = o.number("clearance_weight", so.clearance_weight, Bound::nonNegative());
  so.motion_resolution_m = o.number("motion_resolution", so.motion_resolution_m, Bound::positive());
  return p;
}

// A key's node, without a second list of its map's keys (the readers check them): the child
// when written, else the parent, where a message about a default is located.
YamlValue child(const YamlValue& parent, const std::string& key) {
  const YAML::Node& n = parent.node;
  if (n.IsMap() && n[key].IsDefined()) return {n[key], parent.path + "." + key};
  return parent;
}

// The planner's cost, known from the world's bounds before any grid is allocated.
void checkPlannerCost(const MapReader& s, const Scenario& sc) {
  // --allow-large lifts every limit but the grid's 32-bit indices (kMaxLazyGridCells).
  const bool allow_large = s.source().options.allow_large;
  const YamlValue planner = s.value("planner");
  if (sc.planner.type != PlannerType::kStraight) {
    const Eigen::Vector3d extent_m = sc.world.bounds.max_W - sc.world.bounds.min_W;
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) {
      cells *= std::max(1.0, std::ceil(extent_m[a] / sc.planner.resolution_m - 1e-9));
    }
    // What keeps an array over every cell (InputLimits): then the grid's cost is its volume.
    const char* dense_user = nullptr;
    if (plannerInfo(sc.planner.type).reads_every_cell) {
      dense_user = "this planner";
    } else if (sc.disturbances.sensors.range) {  // re-planning needs one too
      dense_user = "the online map of a range sensor";
    }
    // Jump point search and the sampling planners: a grid computed where they go.
    const bool lazy =
        dense_user == nullptr && (isSamplingPlanner(sc.planner.type) ||
                                  (sc.planner.type == PlannerType::kAstar &&
                                   sc.planner.search == planning::GridSearch::kJumpPoint &&
                                   sc.planner.astar.connectivity == planning::Connectivity::k26));
    const int64_t limit = allow_large || lazy     ? InputLimits::kMaxLazyGridCells
                          : dense_user != nullptr ? InputLimits::kMaxDenseGridCells
                                                  : InputLimits::kMaxGridCells;
    if (!(cells <= static_cast<double>(limit))) {
      std::ostringstream m;
      m << sc.planner.resolution_m << " m over the world bounds " << fmt(extent_m)
        << " m needs a grid of " << formatCount(cells) << " cells";
      if (limit == InputLimits::kMaxLazyGridCells) {
        m << "; at most 2^31 - 1 = " << formatCount(limit) << " (its cells are 32-bit indices)";
      } else if (dense_user != nullptr) {
        m << " (" << formatBytes(cells * InputLimits::kGridBytesPerCell) << ", " << dense_user
          << " keeps every cell); at most 2^25 = " << formatCount(limit);
      } else {
        m << " (" << formatBytes(cells * InputLimits::kGridReservedBytesPerCell)
          << " of address space, mapped where the objects and the search go); at most 2^27 = "
          << formatCount(limit) << " with planner.search: astar (jps: 2^31 - 1)";
      }
      m << " cells: use a coarser resolution"
        << (limit == InputLimits::kMaxLazyGridCells ? "" : " (--allow-large lifts this)");
      failAt(s.source(), child(planner, "resolution"), m.str());
    }
  }
  if (allow_large) return;
  if (isSamplingPlanner(sc.planner.type)) {
    // RRT-Connect's connect loop and the motion check step by these between two looks at the
    // time limit: a step far below the world's size never returns (range 1e-9 m ran past its
    // 1 s limit until killed).
    const double diagonal_m = (sc.world.bounds.max_W - sc.world.bounds.min_W).norm();
    const double least_m = InputLimits::kMinSamplingStepFraction * diagonal_m;
    const YamlValue o = child(planner, "ompl");
    const auto check = [&](const char* key, double step_m, bool zero_is_default) {
      if ((zero_is_default && step_m == 0.0) || step_m >= least_m) return;
      std::ostringstream m;
      m << "a step of " << step_m << " m over the world's diagonal of " << diagonal_m
        << " m takes up to " << formatCount(diagonal_m / step_m)
        << " steps between two checks of the time limit; at least "
        << InputLimits::kMinSamplingStepFraction << " of the diagonal, " << least_m << " m"
        << (zero_is_default ? " (0: OMPL's default)" : "") << " (--allow-large lifts this)";
      failAt(s.source(), child(o, key), m.str());
    };
    check("range", sc.planner.ompl.range_m, true);
    check("motion_resolution", sc.planner.ompl.motion_resolution_m, false);
  }
  const bool colony =
      sc.planner.type == PlannerType::kApfAco || sc.planner.type == PlannerType::kAco;
  const double walks = static_cast<double>(sc.planner.apf_aco.ants) * sc.planner.apf_aco.iterations;
  if (colony && walks > static_cast<double>(InputLimits::kMaxAntWalks)) {
    const YamlValue c = child(planner, "apf_aco");
    const YamlValue iterations = child(c, "iterations");
    const YamlValue at = iterations.path != c.path ? iterations : child(c, "ants");
    failAt(s.source(), at,
           "ants x iterations = " + formatCount(walks) + " ant walks; at most " +
               formatCount(InputLimits::kMaxAntWalks) + " (--allow-large lifts this)");
  }
}

// What the file's keys allow but would fly wrongly or silently do nothing (not lifted by
// --allow-large: these are no costs).
void checkConsistency(const MapReader& s, const Scenario& sc) {
  // OMPL's motion check steps at most motion_resolution where it is near an obstacle: a longer
  // step than the inflated sphere's radius can pass a wall between two checks (5 m went through
  // a 1 m wall of planner_u_escape).
  const double inflation_m = planningInflation_m(sc);
  if (isSamplingPlanner(sc.planner.type) && sc.planner.ompl.motion_resolution_m > inflation_m) {
    std::ostringstream m;
    m << "a step of " << sc.planner.ompl.motion_resolution_m
      << " m is longer than the sphere the planner checks, safety_radius + the vehicle's "
         "collision_radius = "
      << inflation_m
      << " m, so a motion could pass through an obstacle between two checks; at most "
      << inflation_m << " m";
    failAt(s.source(), child(child(s.value("planner"), "ompl"), "motion_resolution"), m.str());
  }
  // The camera's fixes are fused by the EKF only; with the true state they changed nothing.
  if (sc.disturbances.sensors.preset == SensingPreset::kVisual &&
      sc.controller.estimator != Estimator::kEkf) {
    failAt(s.source(), child(child(s.value("disturbances"), "sensors"), "preset"),
           "the visual preset's camera fixes are fused by the EKF: it needs "
           "controller.estimator: ekf (with the default estimator, truth, the controller is "
           "given the true state and the camera changes nothing)");
  }
  // Random obstacles are named random_1 .. random_<count>: a name of the world or a moving
  // obstacle among them would name two things in every run.
  if (sc.monte_carlo.obstacles && sc.monte_carlo.obstacles->count > 0) {
    const int count = sc.monte_carlo.obstacles->count;
    std::vector<std::pair<std::string, std::string>> names;  // name, what it names
    for (const WorldObject& o : sc.world.objects) names.emplace_back(o.name, "a world object");
    for (const PowerLine& l : sc.world.power_lines) names.emplace_back(l.name, "a power line");
    for (const LandingPad& p : sc.world.landing_pads) names.emplace_back(p.name, "a landing pad");
    for (const DynamicObstacle& d : sc.disturbances.dynamic_obstacles) {
      names.emplace_back(d.name, "a dynamic obstacle");
    }
    for (const auto& [name, what] : names) {
      const std::string digits = name.rfind("random_", 0) == 0 ? name.substr(7) : "";
      const bool canonical = !digits.empty() && digits[0] != '0' && digits.size() <= 6 &&
                             digits.find_first_not_of("0123456789") == std::string::npos;
      if (canonical && std::stoi(digits) <= count) {
        const YamlValue obstacles = child(s.value("monte_carlo"), "obstacles");
        failAt(s.source(), child(obstacles, "count"),
               "the random obstacles are named random_1 to random_" + std::to_string(count) +
                   ", and '" + name + "' already names " + what + " (world " + sc.world.name +
                   ", " + sc.world.file + "); rename it");
      }
    }
  }
}

TrajectoryParams readTrajectory(const MapReader& s) {
  const MapReader r = s.map("trajectory");
  TrajectoryParams t;
  t.smoothing = r.choice<Smoothing>("smoothing", t.smoothing,
                                    {{"bspline", Smoothing::kBspline}, {"none", Smoothing::kNone}});
  t.max_speed_mps = r.number("max_speed", t.max_speed_mps, Bound::positive());
  t.max_accel_mps2 = r.number("max_accel", t.max_accel_mps2, Bound::positive());
  t.max_jerk_mps3 = r.number("max_jerk", t.max_jerk_mps3, Bound::positive());
  return t;
}

ControllerParams readController(const MapReader& s, const VehicleParams& design) {
  const MapReader r = s.map("controller");
  ControllerParams c;
  c.preset = r.choice<ControllerPreset>("preset", c.preset, control::kControllerPresetNames);
  c.estimator = r.choice<Estimator>("estimator", c.estimator,
                                    {{"truth", Estimator::kTruth}, {"ekf", Estimator::kEkf}});
  c.reactive = r.boolean("reactive", c.reactive);
  const MapReader a = r.map("avoidance");
  control::ReactiveParams& av = c.avoidance;
  // 0: the layer dodges contact only (its margin is a share of the radius), as
  // planner.safety_radius 0 plans against the vehicle's collision radius alone.
  av.safety_radius_m =
      a.number("safety_radius", av.safety_radius_m, Bound::nonNegative().checkedByLibrary());
  const Bound positive = Bound::positive().checkedByLibrary();
  av.horizon_s = a.number("horizon", av.horizon_s, positive);
  av.max_offset_m = a.number("max_offset", av.max_offset_m, positive);
  av.max_speed_mps = a.number("max_speed", av.max_speed_mps, positive);
  av.max_accel_mps2 = a.number("max_accel", av.max_accel_mps2, positive);
  av.vertical_dodge = a.boolean("vertical", av.vertical_dodge);
  try {
    av.validate();
  } catch (const InvalidValue& e) {
    relocate(a, e, keyOfField(e.name()));
  }
  // The MPC replaces the position loop and keeps the cascade's attitude and rate loops.
  const control::VehicleConfig designed_for = controlConfig(design);
  c.gains = control::controllerPreset(c.preset).gains(designed_for);
  readLoop(r, "position", c.gains.position);
  readLoop(r, "attitude", c.gains.attitude);
  readLoop(r, "rate", c.gains.rate);
  // A landing's final descent: the preset's schedule, or the position loop where it has none.
  if (r.has("final_descent") || c.gains.final_descent) {
    control::LoopGains descent = c.gains.final_descent.value_or(c.gains.position);
    readLoop(r, "final_descent", descent);
    c.gains.final_descent = descent;
  }
  c.gains.max_tilt_rad =
      r.number("max_tilt_deg", c.gains.max_tilt_rad / kDegToRad,
               Bound{0.0, 90.0, true, true, "an angle in (0, 90) degrees"}.checkedByLibrary()) *
      kDegToRad;
  // The vehicle model's terms (docs/control.md "The model's terms"), over the preset's.
  control::ModelTerms& terms = c.gains.terms;
  const MapReader ff = r.map("feedforward");
  terms.drag_feedforward = ff.boolean("drag", terms.drag_feedforward);
  terms.rate_feedforward = ff.boolean("rates", terms.rate_feedforward);
  const MapReader ob = r.map("disturbance_observer");
  terms.disturbance_observer = ob.boolean("enabled", terms.disturbance_observer);
  control::DisturbanceObserverParams& op = terms.observer;
  const Bound time_constant = Bound::positive().checkedByLibrary();
  op.force_time_constant_s =
      ob.number("force_time_constant", op.force_time_constant_s, time_constant);
  op.moment_time_constant_s =
      ob.number("moment_time_constant", op.moment_time_constant_s, time_constant);
  op.wind_time_constant_s = ob.number("wind_time_constant", op.wind_time_constant_s, time_constant);
  try {
    op.validate();
  } catch (const InvalidValue& e) {
    relocate(ob, e, keyOfField(e.name()));
  }
  terms.budget_anti_windup = r.boolean("integral_budget", terms.budget_anti_windup);
  try {
    control::validate(c.gains);
  } catch (const InvalidValue& e) {
    // The cascade's tilt is in radians, the file's in degrees.
    if (e.name() == "max_tilt_rad" && r.has("max_tilt_deg")) {
      r.fail(r.value("max_tilt_deg"), "expected an angle in (0, 90) degrees (max_tilt_rad " +
                                          e.expected() + "), got " +
                                          r.value("max_tilt_deg").node.Scalar());
    }
    relocate(r, e, e.name());
  }
  if (r.has("indi") && c.preset != ControllerPreset::kIndi) {
    r.fail(r.value("indi"), "controller.indi applies only with controller.preset: indi");
  }
  const MapReader indi = r.map("indi");
  c.indi.filter_cutoff_hz = indi.number("filter_cutoff_hz", c.indi.filter_cutoff_hz,
                                        Bound::positive().checkedByLibrary());
  if (r.has("mpc") && c.preset != ControllerPreset::kMpc) {
    r.fail(r.value("mpc"), "controller.mpc applies only with controller.preset: mpc");
  }
  const MapReader m = r.map("mpc");
  control::MpcParams& mp = c.mpc;
  mp.horizon_steps = static_cast<int>(m.integer("horizon_steps", mp.horizon_steps, 1, 100));
  mp.step_s = m.number("step", mp.step_s, Bound::positive().checkedByLibrary());
  // At most once per control step: a rate above sim.control_hz solves at every step.
  const Bound solve_rate{0.0, 1.0 / control::MpcParams::kMinSolvePeriod_s, true, false,
                         "a rate in (0, 10000] Hz"};
  mp.solve_period_s =
      1.0 / m.number("solve_hz", 1.0 / mp.solve_period_s, solve_rate.checkedByLibrary());
  mp.max_climb_speed_mps = m.number("max_climb_speed", mp.max_climb_speed_mps, Bound::positive());
  mp.max_descent_speed_mps =
      m.number("max_descent_speed", mp.max_descent_speed_mps, Bound::positive());
  // The vertical bound leaves a fifth of the vehicle's climb authority to the attitude loops
  // (docs/control.md "Gains from the vehicle"); the f450's 5 m/s^2 is well inside its 14.2.
  const double vertical_mps2 =
      std::min(mp.max_up_accel_mps2, 0.8 * designed_for.maxClimbAcceleration_mps2());
  mp.max_up_accel_mps2 = mp.max_down_accel_mps2 =
      m.number("max_vertical_accel", vertical_mps2, Bound::positive());
  // The tilt limit bounds the horizontal acceleration a level thrust of m g can give.
  mp.max_horizontal_accel_mps2 =
      std::min(mp.max_horizontal_accel_mps2,
               control::kStandardGravity_mps2 * std::tan(c.gains.max_tilt_rad));
  try {
    c.indi.validate();
  } catch (const InvalidValue& e) {
    relocate(indi, e, e.name());
  }
  try {
    mp.validate();
  } catch (const InvalidValue& e) {
    // The MPC's period is the file's rate inverted.
    if (e.name() == "solve_period_s" && m.has("solve_hz")) {
      m.fail(m.value("solve_hz"), "expected " + solve_rate.words + " (solve_period_s " +
                                      e.expected() + "), got " + m.value("solve_hz").node.Scalar());
    }
    relocate(m, e, keyOfField(e.name()));
  }
  return c;
}

// The required `region: {min, max}` of `parent`: a box inside the world's bounds.
Bounds readRegion(const MapReader& parent, const World& world) {
  parent.required("region");
  const MapReader region = parent.map("region");
  Bounds b;
  b.min_W = region.requiredVec3("min");
  b.max_W = region.requiredVec3("max");
  if ((b.min_W.array() > b.max_W.array()).any()) {
    region.fail(region.value("max"), "expected max >= min on every axis, got min " + fmt(b.min_W) +
                                         ", max " + fmt(b.max_W));
  }
  if (!world.bounds.contains(b.min_W) || !world.bounds.contains(b.max_W)) {
    region.fail(parent.value("region"), "the region must lie inside the world bounds [" +
                                            fmt(world.bounds.min_W) + ", " +
                                            fmt(world.bounds.max_W) + "] (" + world.file + ")");
  }
  return b;
}

RangeSensorParams readRangeSensor(const MapReader& sensors, const Bound& sensor_rate,
                                  int physics_hz) {
  // The angles' keys carry the contract's unit suffix; the names without it are refused with
  // the new ones (they meant degrees too).
  if (const YamlValue range = sensors.value("range"); range.node.IsMap()) {
    for (const char* old_key : {"horizontal_fov", "vertical_fov"}) {
      if (range.node[old_key].IsDefined()) {
        sensors.fail({range.node[old_key], range.path + "." + old_key},
                     std::string("renamed ") + old_key + "_deg (degrees); write " + old_key +
                         "_deg instead of " + old_key);
      }
    }
  }
  const MapReader r = sensors.map("range");
  (void)r.required("type");
  const RangeSensorType type = r.choice<RangeSensorType>(
      "type", RangeSensorType::kLidar,
      {{"lidar", RangeSensorType::kLidar}, {"depth", RangeSensorType::kDepth}});
  RangeSensorParams p = rangeSensorDefaults(type);
  if (r.has("preset")) {
    const RangeSensorPreset preset = r.choice<RangeSensorPreset>(
        "preset", RangeSensorPreset::kVlp16,
        {{"vlp16", RangeSensorPreset::kVlp16}, {"d435", RangeSensorPreset::kD435}});
    if (presetType(preset) != type) {
      const bool lidar_type = type == RangeSensorType::kLidar;
      r.fail(r.value("preset"), "preset '" + r.string("preset", "") + "' is a " +
                                    (lidar_type ? "depth camera" : "lidar") + ", but type is " +
                                    (lidar_type ? "lidar" : "depth"));
    }
    p = rangeSensorPreset(preset);
  }
  const bool lidar = type == RangeSensorType::kLidar;
  p.horizontal_fov_deg =
      r.number("horizontal_fov_deg", p.horizontal_fov_deg,
               lidar ? Bound{0.0, 360.0, true, false, "an angle in (0, 360] deg"}
                     : Bound{0.0, 180.0, true, true, "an angle in (0, 180) deg"});
  p.vertical_fov_deg = r.number("vertical_fov_deg", p.vertical_fov_deg,
                                lidar ? Bound{0.0, 180.0, true, false, "an angle in (0, 180] deg"}
                                      : Bound{0.0, 180.0, true, true, "an angle in (0, 180) deg"});
  p.horizontal_beams = static_cast<int>(
      r.integer("horizontal_beams", p.horizontal_beams, 1, InputLimits::kMaxRangeBeamsPerScan));
  p.vertical_beams = static_cast<int>(
      r.integer("vertical_beams", p.vertical_beams, 1, InputLimits::kMaxRangeBeamsPerScan));
  if (p.beamCount() > InputLimits::kMaxRangeBeamsPerScan) {
    r.fail(r.has("vertical_beams") ? r.value("vertical_beams") : r.value("horizontal_beams"),
           "a scan of horizontal_beams x vertical_beams = " + std::to_string(p.beamCount()) +
               " beams; at most " + std::to_string(InputLimits::kMaxRangeBeamsPerScan));
  }
  p.min_range_m = r.number("min_range", p.min_range_m, Bound::nonNegative());
  p.max_range_m =
      r.number("max_range", p.max_range_m,
               Bound{0.0, RangeSensorParams::kMaxRange_m, true, false, "a range in (0, 10000] m"}
                   .checkedByLibrary());
  p.rate_hz =
      r.number("rate_hz", std::min(p.rate_hz, static_cast<double>(physics_hz)), sensor_rate);
  p.sigma_m = r.number("sigma", p.sigma_m, Bound::nonNegative());
  p.dropout = r.number("dropout", p.dropout,
                       Bound{0.0, 1.0, false, true, "a probability in [0, 1)"}.checkedByLibrary());
  p.beam_divergence_rad = r.number("beam_divergence", p.beam_divergence_rad,
                                   Bound{0.0, RangeSensorParams::kMaxBeamDivergence_rad, false,
                                         false, "an angle in [0, 0.5] rad"}
                                       .checkedByLibrary());
  p.min_return_fraction =
      r.number("min_return_fraction", p.min_return_fraction,
               Bound{0.0, 1.0, true, false, "a fraction in (0, 1]"}.checkedByLibrary());
  p.discretize = r.boolean("discretize", p.discretize);
  const MapReader mount = r.map("mount");
  p.mount_xyz_m = mount.vec3("xyz", p.mount_xyz_m);
  p.mount_rpy_deg = mount.vec3("rpy_deg", p.mount_rpy_deg);
  try {
    p.validate();
  } catch (const InvalidValue& e) {
    // A min_range at or past the type's default max_range is min_range's fault.
    if (e.name() == "max_range_m" && !r.has("max_range") && r.has("min_range")) {
      r.fail(r.value("min_range"), "expected a number below max_range (" + e.value() +
                                       " m, the default), got " +
                                       r.value("min_range").node.Scalar());
    }
    relocate(r, e, keyOfField(e.name()));
  }
  return p;
}

// The fixes' parameters as read from `r` (disturbances.sensors.gps or .visual), checked by
// GpsParams::validate() and its refusal relocated to r's key.
void validateFix(const MapReader& r, const GpsParams& g) {
  try {
    g.validate();
  } catch (const InvalidValue& e) {
    static constexpr std::pair<std::string_view, std::string_view> kKeys[] = {
        {"sigma_m", "sigma"},
        {"latency_s", "latency"},
        {"bias_walk_m_per_sqrt_s", "bias_walk"},
        {"dropout_probability", "dropout"},
        {"dropout_mean_fixes", "dropout_mean_frames"}};
    std::string_view key = e.name();
    for (const auto& [field, file_key] : kKeys) {
      if (field == key) key = file_key;
    }
    relocate(r, e, key);
  }
}

Disturbances readDisturbances(const MapReader& s, const World& world, int physics_hz) {
  // A sensor samples on physics steps, so it cannot be faster than them.
  const Bound sensor_rate{0.0, static_cast<double>(physics_hz), true, false,
                          "a rate in (0, sim.physics_hz = " + std::to_string(physics_hz) + "] Hz"};
  const MapReader r = s.map("disturbances");
  Disturbances d;
  const MapReader w = r.map("wind");
  d.wind.mean_mps = w.vec3("mean", d.wind.mean_mps);
  d.wind.reference_height_m =
      w.number("reference_height", d.wind.reference_height_m, Bound::positive());
  d.wind.shear_exponent =
      w.number("shear_exponent", d.wind.shear_exponent, Bound::closed(0.0, 1.0));
  if (w.has("turbulence") && w.value("turbulence").node.IsMap()) {
    const MapReader t = w.map("turbulence");
    d.wind.turbulence = Turbulence::kExplicit;
    d.wind.turbulence_sigma_mps = t.requiredVec3("sigma", Bound::positive());
    d.wind.turbulence_length_m = t.requiredVec3("length", Bound::positive());
  } else {
    d.wind.turbulence = w.choice<Turbulence>("turbulence", d.wind.turbulence,
                                             {{"none", Turbulence::kNone},
                                              {"light", Turbulence::kLight},
                                              {"moderate", Turbulence::kModerate},
                                              {"severe", Turbulence::kSevere}});
  }
  for (const YamlValue& g : w.sequence("gusts")) {
    const MapReader gr(g.node, g.path, s.source());
    Gust gust;
    gust.start_s = gr.requiredNumber("start", Bound::nonNegative());
    gust.duration_s = gr.requiredNumber("duration", Bound::positive());
    gust.amplitude_mps = gr.requiredVec3("amplitude");
    d.wind.gusts.push_back(gust);
  }
  const MapReader sensors = r.map("sensors");
  d.sensors.preset = sensors.choice<SensingPreset>(
      "preset", d.sensors.preset,
      {{"gps", SensingPreset::kGps}, {"visual", SensingPreset::kVisual}});
  GpsParams& g = d.sensors.gps;
  // The gps block is read under either preset, so that one file flies with both (the
  // comparison of docs/paper_results.md); under visual the camera's fixes replace it.
  const MapReader gps = sensors.map("gps");
  g.sigma_m = gps.number("sigma", g.sigma_m, Bound::nonNegative());
  g.rate_hz =
      gps.number("rate_hz", std::min(g.rate_hz, static_cast<double>(physics_hz)), sensor_rate);
  const Bound latency = Bound{0.0, GpsParams::kMaxLatency_s, false, false, "a latency in [0, 1] s"}
                            .checkedByLibrary();
  g.latency_s = gps.number("latency", g.latency_s, latency);
  g.bias_walk_m_per_sqrt_s =
      gps.number("bias_walk", g.bias_walk_m_per_sqrt_s, Bound::nonNegative());
  validateFix(gps, g);
  if (d.sensors.preset == SensingPreset::kGps && sensors.has("visual")) {
    sensors.fail(sensors.value("visual"),
                 "the camera's parameters apply only with disturbances.sensors.preset: visual");
  }
  if (d.sensors.preset == SensingPreset::kVisual) {
    // A downward camera's pose pipeline (docs/sensing.md "Visual feedback").
    const MapReader cam = sensors.map("visual");
    g = visualPositionFix();
    g.rate_hz =
        cam.number("rate_hz", std::min(g.rate_hz, static_cast<double>(physics_hz)), sensor_rate);
    g.latency_s = cam.number("latency", g.latency_s, latency);
    g.sigma_m = cam.number("sigma", g.sigma_m, Bound::nonNegative());
    g.sigma_per_m = cam.number("sigma_per_m", g.sigma_per_m, Bound::nonNegative());
    g.dropout_probability =
        cam.number("dropout", g.dropout_probability,
                   Bound{0.0, 1.0, false, true, "a probability in [0, 1)"}.checkedByLibrary());
    g.dropout_mean_fixes =
        cam.number("dropout_mean_frames", g.dropout_mean_fixes,
                   Bound{1.0, 1e300, false, false, "a number of frames >= 1"}.checkedByLibrary());
    validateFix(cam, g);
  }
  const MapReader imu = sensors.map("imu");
  ImuParams& i = d.sensors.imu;
  i.rate_hz =
      imu.number("rate_hz", std::min(i.rate_hz, static_cast<double>(physics_hz)), sensor_rate);
  i.gyro_noise_radps = imu.number("gyro_noise", i.gyro_noise_radps, Bound::nonNegative());
  i.accel_noise_mps2 = imu.number("accel_noise", i.accel_noise_mps2, Bound::nonNegative());
  i.gyro_bias_walk = imu.number("gyro_bias_walk", i.gyro_bias_walk, Bound::nonNegative());
  i.accel_bias_walk = imu.number("accel_bias_walk", i.accel_bias_walk, Bound::nonNegative());
  const MapReader obs = sensors.map("obstacles");
  ObstacleSensorParams& os = d.sensors.obstacles;
  os.range_m = obs.number("range", os.range_m, Bound::positive().checkedByLibrary());
  os.sigma_m = obs.number("sigma", os.sigma_m, Bound::nonNegative());
  os.rate_hz =
      obs.number("rate_hz", std::min(os.rate_hz, static_cast<double>(physics_hz)), sensor_rate);
  try {
    os.validate();
  } catch (const InvalidValue& e) {
    relocate(obs, e, keyOfField(e.name()));
  }
  if (sensors.has("range")) d.sensors.range = readRangeSensor(sensors, sensor_rate, physics_hz);

  std::set<std::string> names;
  for (const YamlValue& o : r.sequence("dynamic_obstacles")) {
    const MapReader orr(o.node, o.path, s.source());
    DynamicObstacle ob;
    ob.name = orr.requiredString("name");
    if (!names.insert(ob.name).second) {
      orr.fail(orr.value("name"), "duplicate dynamic obstacle name '" + ob.name + "'");
    }
    // Reports name every object once, moving or not.
    const bool taken = ob.name == "ground" || world.findLine(ob.name) || world.findPad(ob.name) ||
                       std::any_of(world.objects.begin(), world.objects.end(),
                                   [&](const WorldObject& w) { return w.name == ob.name; });
    if (taken) {
      orr.fail(orr.value("name"), "'" + ob.name + "' already names something in world '" +
                                      world.name + "' (" + world.file + ")");
    }
    if (orr.has("sphere") == orr.has("box")) {
      orr.fail(o, "expected exactly one shape: 'sphere: {radius}' or 'box: {size}'");
    }
    if (orr.has("sphere")) {
      ob.shape = DynamicObstacleShape::kSphere;
      ob.radius_m = orr.map("sphere").requiredNumber("radius", Bound::positive());
    } else {
      ob.shape = DynamicObstacleShape::kBox;
      ob.size_m = orr.map("box").requiredVec3("size", Bound::positive());
    }
    const std::vector<YamlValue> wps = orr.sequence("waypoints");
    if (wps.empty()) orr.fail(orr.required("waypoints"), "expected at least one waypoint");
    for (const YamlValue& wp : wps) {
      const Eigen::Vector3d p_W = readVec3(s.source(), wp, Bound::any());
      if (!world.bounds.contains(p_W)) {
        failAt(s.source(), wp, fmt(p_W) + " is outside the world bounds (" + world.file + ")");
      }
      ob.waypoints_W.push_back(p_W);
    }
    if (orr.has("random_walk")) {
      ob.motion = DynamicObstacle::Motion::kRandomWalk;
      if (wps.size() != 1) {
        orr.fail(orr.value("waypoints"),
                 "a random walk takes exactly one waypoint, its starting point; got " +
                     std::to_string(wps.size()));
      }
      if (orr.has("loop")) orr.fail(orr.value("loop"), "only read for waypoint paths");
      ob.walk_region = readRegion(orr.map("random_walk"), world);
    }
    ob.speed_mps = orr.number("speed", ob.speed_mps, Bound::positive());
    ob.start_s = orr.number("start", ob.start_s, Bound::nonNegative());
    ob.loop = orr.boolean("loop", ob.loop);
    d.dynamic_obstacles.push_back(ob);
  }
  return d;
}

SimParams readSim(const MapReader& s) {
  const MapReader r = s.map("sim");
  SimParams p;
  p.physics_hz = static_cast<int>(r.integer("physics_hz", p.physics_hz, 1, 1000000));
  p.control_hz = static_cast<int>(r.integer("control_hz", p.control_hz, 1, p.physics_hz));
  if (p.physics_hz % p.control_hz != 0) {
    if (!r.has("control_hz")) {  // the default's fault: located at the value that was written
      r.fail(r.value("physics_hz"), "is not a multiple of the default control_hz (" +
                                        std::to_string(p.control_hz) +
                                        "): give control_hz, a divisor of physics_hz");
    }
    r.fail(r.value("control_hz"), "must divide physics_hz (" + std::to_string(p.physics_hz) +
                                      ") so that control runs every n-th physics step");
  }
  p.log_hz = static_cast<int>(r.integer("log_hz", p.log_hz, 1, p.physics_hz));
  p.clearance_hz =
      static_cast<int>(r.integer("clearance_hz", std::min(p.clearance_hz, p.physics_hz),
                                 std::min(50, p.physics_hz), p.physics_hz));
  p.max_time_s =
      r.number("max_time", p.max_time_s, {0.0, 1e7, true, false, "a time in (0, 1e7] s"});
  p.seed = r.unsignedInteger("seed", p.seed);
  p.detail_log = r.boolean("detail_log", p.detail_log);
  if (r.has("detail_log_hz")) {
    if (!p.detail_log) {
      r.fail(r.value("detail_log_hz"),
             "decimates detail.csv, which only sim.detail_log: true writes; set it, or leave "
             "detail_log_hz out");
    }
    p.detail_log_hz = static_cast<int>(r.integer("detail_log_hz", p.physics_hz, 1, p.physics_hz));
  }
  const double detail_hz = p.detail_log_hz > 0 ? p.detail_log_hz : p.physics_hz;
  p.save_map = r.boolean("save_map", p.save_map);
  // A flight keeps every logged row (the report and the outputs are written from them), and a
  // detail log a row per physics step: both are estimated here, before a step is flown.
  if (!r.source().options.allow_large) {
    const double steps = std::ceil(p.max_time_s * p.physics_hz);
    const double rows = std::ceil(p.max_time_s * p.log_hz) +
                        (p.detail_log ? std::ceil(p.max_time_s * detail_hz) : 0.0);
    const auto at = [&](const char* key) {
      return r.has(key) ? r.value(key) : r.value("max_time");
    };
    if (steps > static_cast<double>(InputLimits::kMaxPhysicsSteps)) {
      r.fail(at("max_time"),
             "max_time x physics_hz is " + formatCount(steps) +
                 " physics steps, above the limit of " +
                 formatCount(static_cast<double>(InputLimits::kMaxPhysicsSteps)) +
                 "; shorten max_time or lower physics_hz (--allow-large lifts this)");
    }
    if (rows > static_cast<double>(InputLimits::kMaxLogRows)) {
      r.fail(
          at(p.detail_log ? (r.has("detail_log_hz") ? "detail_log_hz" : "detail_log") : "log_hz"),
          "max_time x " +
              std::string(!p.detail_log            ? "log_hz"
                          : r.has("detail_log_hz") ? "(log_hz + detail_log_hz, detail_log)"
                                                   : "(log_hz + physics_hz, detail_log)") +
              " is " + formatCount(rows) + " logged rows, " +
              formatBytes(rows * InputLimits::kLogBytesPerRow) +
              " kept in memory, above the limit of " +
              formatCount(static_cast<double>(InputLimits::kMaxLogRows)) +
              " rows; shorten max_time or lower log_hz (--allow-large lifts this)");
    }
  }
  return p;
}

SuccessCriteria readSuccess(const MapReader& s) {
  const MapReader r = s.map("success");
  SuccessCriteria c;
  c.goal_tolerance_m = r.number("goal_tolerance", c.goal_tolerance_m, Bound::positive());
  c.min_clearance_m = r.number("min_clearance", c.min_clearance_m, Bound::nonNegative());
  c.max_touchdown_speed_mps =
      r.number("max_touchdown_speed", c.max_touchdown_speed_mps, Bound::positive());
  c.settle_time_s = r.number("settle_time", c.settle_time_s, Bound::nonNegative());
  return c;
}

// The node at the end of `keys` below `at`, or the deepest one of them written.
YamlValue deepest(YamlValue at, std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    if (!at.node.IsMap() || !at.node[key].IsDefined()) break;
    at = {at.node[key], at.path + "." + key};
  }
  return at;
}

// What a flight costs beyond its steps, known before a step is flown: the range sensor's beams
// (each cast into the world and the online map) and the moving obstacles (each moved and
// checked every step).
void checkFlightCost(const MapReader& s, const Scenario& sc) {
  if (s.source().options.allow_large) return;
  const SimParams& sim = sc.sim;
  if (const auto& range = sc.disturbances.sensors.range) {
    const double beams = static_cast<double>(range->beamCount()) * range->rate_hz * sim.max_time_s;
    if (beams > static_cast<double>(InputLimits::kMaxRangeBeamsPerFlight)) {
      failAt(s.source(), deepest(s.value("disturbances"), {"sensors", "range", "rate_hz"}),
             "beams per scan x rate_hz x sim.max_time is " + formatCount(beams) +
                 " beams cast in one flight (about 1.7 us each), above the limit of " +
                 formatCount(static_cast<double>(InputLimits::kMaxRangeBeamsPerFlight)) +
                 "; use fewer beams, a lower rate or a shorter flight (--allow-large lifts this)");
    }
  }
  // A patrol's legs, each planned, kept in the reference and (flown through) joined: those of the
  // laps that can begin within the flight.
  const Mission& m = sc.mission;
  if (m.type == MissionType::kPatrol && !m.until_reserve) {
    const double legs = static_cast<double>(m.waypoints.size()) *
                            patrolLapsToPlan(m, sc.trajectory, sim.max_time_s) +
                        1.0;
    if (legs > static_cast<double>(InputLimits::kMaxRouteLegs)) {
      failAt(s.source(), deepest(s.value("mission"), {"repeat"}),
             "waypoints x the laps that can begin within sim.max_time is " + formatCount(legs) +
                 " legs, above the limit of " +
                 formatCount(static_cast<double>(InputLimits::kMaxRouteLegs)) +
                 "; use fewer laps or waypoints farther apart, or a shorter flight (--allow-large "
                 "lifts this)");
    }
  }
  const double obstacle_steps = static_cast<double>(sc.disturbances.dynamic_obstacles.size()) *
                                std::ceil(sim.max_time_s * sim.physics_hz);
  if (obstacle_steps > static_cast<double>(InputLimits::kMaxObstacleSteps)) {
    failAt(s.source(), deepest(s.value("disturbances"), {"dynamic_obstacles"}),
           std::to_string(sc.disturbances.dynamic_obstacles.size()) +
               " moving obstacles x sim.max_time x physics_hz is " + formatCount(obstacle_steps) +
               " obstacle steps, above the limit of " +
               formatCount(static_cast<double>(InputLimits::kMaxObstacleSteps)) +
               "; use fewer obstacles or a shorter flight (--allow-large lifts this)");
  }
}

ReplanningParams readReplanning(const MapReader& s, const SimParams& sim, const Mission& mission,
                                bool range_sensor) {
  const MapReader r = s.map("replanning");
  ReplanningParams p;
  p.enabled = r.boolean("enabled", p.enabled);
  if (p.enabled && mission.type == MissionType::kLand) {
    r.fail(r.value("enabled"), "re-planning flies goto and inspect_line missions, not land");
  }
  if (p.enabled &&
      (mission.type == MissionType::kWaypoints || mission.type == MissionType::kPatrol)) {
    r.fail(r.value("enabled"),
           "re-planning flies goto and inspect_line missions, not waypoints or patrol (each of "
           "their legs is planned before the flight)");
  }
  if (p.enabled && mission.return_home_pct) {
    r.fail(r.value("enabled"),
           "re-planning is not combined with mission.return_home_pct (the flight home is planned "
           "once, on the known world)");
  }
  if (p.enabled && !range_sensor) {
    r.fail(r.value("enabled"),
           "re-planning watches the map a range sensor builds, which without one never changes: "
           "add disturbances.sensors.range, or set enabled: false");
  }
  // At most one check per control step: the check runs on the control steps.
  p.rate_hz = r.number(
      "rate_hz", p.rate_hz,
      {0.0, static_cast<double>(sim.control_hz), true, false, "a rate in (0, sim.control_hz] Hz"});
  p.horizon_s = r.number("horizon_s", p.horizon_s, {0.0, 1e4, true, false, "a time in (0, 1e4] s"});
  p.planning_allowance_s = r.number("planning_allowance_s", p.planning_allowance_s,
                                    {0.0, 60.0, false, false, "a time in [0, 60] s"});
  p.stop_late = r.boolean("stop_late", p.stop_late);
  p.blocked_timeout_s = r.number("blocked_timeout_s", p.blocked_timeout_s,
                                 {0.0, 1e7, true, false, "a time in (0, 1e7] s"});
  return p;
}

RandomObstacles readRandomObstacles(const MapReader& mc, const World& world) {
  const MapReader r = mc.map("obstacles");
  RandomObstacles o;
  o.where = locate(mc.source(), mc.value("obstacles"));
  o.count = static_cast<int>(r.integer("count", 0, 0, 100000));
  o.object_class = r.choice<ObjectClass>("class", ObjectClass::kGeneric,
                                         {{"tower", ObjectClass::kTower},
                                          {"tree", ObjectClass::kTree},
                                          {"building", ObjectClass::kBuilding},
                                          {"hill", ObjectClass::kHill},
                                          {"generic", ObjectClass::kGeneric}});
  const int shapes = r.has("box") + r.has("sphere") + r.has("cylinder") + r.has("mesh");
  if (shapes != 1) {
    r.fail(mc.value("obstacles"),
           "expected exactly one shape: 'box: {size}', 'sphere: {radius}', "
           "'cylinder: {radius, height}' or 'mesh: FILE'");
  }
  if (r.has("scale") && !r.has("mesh")) r.fail(r.value("scale"), "only read with 'mesh'");
  if (r.has("box")) {
    o.shape = BoxShape{r.map("box").requiredVec3("size", Bound::positive())};
  } else if (r.has("sphere")) {
    o.shape = SphereShape{r.map("sphere").requiredNumber("radius", Bound::positive())};
  } else if (r.has("cylinder")) {
    const MapReader c = r.map("cylinder");
    o.shape = CylinderShape{c.requiredNumber("radius", Bound::positive()),
                            c.requiredNumber("height", Bound::positive())};
  } else {
    const YamlValue mv = r.value("mesh");
    MeshShape m;
    m.file = resolveRelative(mc.source().file, readString(mc.source(), mv));
    m.scale = r.vec3("scale", m.scale, Bound::positive());
    try {
      m.mesh = loadMesh(m.file, mc.source().options);
    } catch (const MeshLoadError& e) {
      r.fail(mv, e.what());
    }
    if (m.scale != Eigen::Vector3d::Ones()) {
      auto scaled = std::make_shared<TriangleMesh>(*m.mesh);
      for (Eigen::Vector3d& v : scaled->vertices_m) v = v.cwiseProduct(m.scale);
      m.mesh = std::move(scaled);
    }
    o.shape = m;
  }
  o.region = readRegion(r, world);
  if (r.has("yaw_deg")) {
    const std::vector<double> y = readNumbers(mc.source(), r.value("yaw_deg"), 2, Bound::any());
    if (y[0] > y[1]) r.fail(r.value("yaw_deg"), "expected [lo, hi] with lo <= hi");
    o.yaw_deg = {y[0], y[1]};
  }
  o.min_spacing_m = r.number("min_spacing", 0.0, Bound::nonNegative());
  o.keep_clear_m = r.number("keep_clear", 0.0, Bound::nonNegative());
  o.known = r.boolean("known", o.known);
  return o;
}

MonteCarloParams readMonteCarlo(const MapReader& s, const World& world) {
  const MapReader r = s.map("monte_carlo");
  MonteCarloParams mc;
  mc.runs = static_cast<int>(r.integer("runs", mc.runs, 1, 10000000));
  mc.seed = r.unsignedInteger("seed", mc.seed);
  for (const YamlValue& v : r.sequence("variations")) {
    const MapReader vr(v.node, v.path, s.source());
    Variation var;
    var.where = locate(s.source(), v);
    var.path = vr.requiredString("path");
    // The key below the scenario, as a --set names it (a leading "scenario." is optional).
    const auto keyOf = [](const std::string& path) {
      return path.rfind("scenario.", 0) == 0 ? path.substr(9) : path;
    };
    if (keyOf(var.path) == "sim.seed") {
      vr.fail(vr.value("path"),
              "each run's seed comes from monte_carlo.seed and the run's index, which would "
              "overwrite a variation of sim.seed: set monte_carlo.seed instead");
    }
    for (const Variation& earlier : mc.variations) {
      if (keyOf(earlier.path) == keyOf(var.path)) {
        vr.fail(vr.value("path"), "'" + var.path + "' is varied twice; vary it once");
      }
    }
    const int kinds = vr.has("uniform") + vr.has("normal") + vr.has("choice");
    if (kinds != 1) {
      vr.fail(v,
              "expected exactly one of 'uniform: [lo, hi]', 'normal: [mean, "
              "sigma]', "
              "'choice: [...]'");
    }
    if (vr.has("truncate") && !vr.has("normal")) {
      vr.fail(vr.value("truncate"), "only read with 'normal'");
    }
    if (vr.has("uniform")) {
      var.kind = Variation::Kind::kUniform;
      const std::vector<double> u = readNumbers(s.source(), vr.value("uniform"), 2, Bound::any());
      if (u[0] > u[1]) vr.fail(vr.value("uniform"), "expected [lo, hi] with lo <= hi");
      var.a = u[0];
      var.b = u[1];
    } else if (vr.has("normal")) {
      var.kind = Variation::Kind::kNormal;
      const std::vector<double> n = readNumbers(s.source(), vr.value("normal"), 2, Bound::any());
      if (n[1] < 0) vr.fail(vr.value("normal"), "expected [mean, sigma] with sigma >= 0");
      var.a = n[0];
      var.b = n[1];
      if (vr.has("truncate")) {
        const std::vector<double> t =
            readNumbers(s.source(), vr.value("truncate"), 2, Bound::any());
        if (t[0] >= t[1]) vr.fail(vr.value("truncate"), "expected [lo, hi] with lo < hi");
        var.truncate = std::make_pair(t[0], t[1]);
      }
    } else {
      var.kind = Variation::Kind::kChoice;
      for (const YamlValue& c : vr.sequence("choice")) {
        var.choices.push_back(readString(s.source(), c));
      }
      if (var.choices.empty()) vr.fail(vr.value("choice"), "expected at least one choice");
    }
    mc.variations.push_back(var);
  }
  if (r.has("obstacles")) mc.obstacles = readRandomObstacles(r, world);
  return mc;
}

// A stretch's sorties (docs/osm.md, "Sorties"): the stretch and its split, the flown sortie's
// take-off point as the start and the end, and the world cropped to what the
// sortie flies over, grown by kSortieMargin_m (chosen: room for the planner's way round what
// stands in it).
constexpr double kSortieMargin_m = 100.0;

void resolveSorties(const MapReader& s, Scenario& sc, MissionKeys& keys) {
  Mission& m = sc.mission;
  if (m.type != MissionType::kInspectLine || !m.line.empty()) return;
  const MapReader r = missionReader(s);
  StretchRequest q;
  q.circuit = m.circuit;
  q.from_tower = m.from_tower;
  q.to_tower = m.to_tower;
  q.start_W = m.start_W;
  q.standoff_m = m.standoff_m;
  q.height_offset_m = m.height_offset_m;
  q.circuit_key = keys.circuit;
  q.from_key = r.where("from_tower");
  q.to_key = r.where("to_tower");
  m.stretch = lineStretch(sc.world, q);
  const bool given = !m.takeoff_points_W.empty();
  const std::vector<Eigen::Vector3d> takeoffs =
      given ? m.takeoff_points_W : std::vector<Eigen::Vector3d>{m.start_W};
  // A sortie should end within the flight's time limit: its estimate ran 2.3 to 3.9 % short of
  // the flights (docs/vehicle.md), so spans are split at most sim.max_time / kSortieTimeMargin
  // apart; one span longer than that is still flown, alone (Sortie::over_time_limit).
  constexpr double kSortieTimeMargin = 1.1;
  m.sorties = planSorties(m.stretch, takeoffs, sc.vehicle, sc.trajectory.max_speed_mps,
                          sc.trajectory.max_accel_mps2, sc.success.settle_time_s, m.reserve_pct,
                          sc.sim.max_time_s / kSortieTimeMargin);
  const SortiePlan& plan = m.sorties;
  const YamlValue takeoff_key = given ? r.value("takeoff_points") : r.value("start");
  if (plan.unreachable) {
    const StretchSpan& span = m.stretch[static_cast<std::size_t>(*plan.unreachable)];
    const Sortie& best = *plan.unreachable_best;
    std::ostringstream msg;
    const SortieEnds ends = sortieEnds(m.stretch, best);
    msg << "span " << *plan.unreachable + 1 << " of the stretch ("
        << (span.from_tower.empty() ? span.lines.front() : span.from_tower + " to " + span.to_tower)
        << ") needs ";
    if (!ends.whole_spans()) {
      msg << "even for its piece from " << ends.from_m << " to " << ends.to_m << " m along it ";
    }
    msg << best.energy_Wh << " Wh from the nearest take-off point " << fmt(best.takeoff_W) << " ("
        << best.transit_m << " m out and back, " << best.pass_m << " m along it at "
        << plan.model.speed_mps << " m/s), more than the " << *plan.model.usable_Wh
        << " Wh a sortie may use (the pack gives " << *plan.model.endurance_Wh << " Wh at "
        << plan.model.power_W << " W, less reserve_pct " << m.reserve_pct
        << " %): add a take-off point nearer it, or lower reserve_pct";
    r.fail(takeoff_key, msg.str());
  }
  const int count = static_cast<int>(plan.sorties.size());
  const int flown = m.all_sorties ? 1 : m.sortie;
  if (flown > count) {
    r.fail(r.value("sortie"), "the stretch is flown in " + std::to_string(count) +
                                  " sorties (uavsim plan lists them); expected 1 to " +
                                  std::to_string(count) + " or all");
  }
  m.sortie = flown;
  const Sortie& sortie = plan.sorties[static_cast<std::size_t>(flown - 1)];
  m.start_W = sortie.takeoff_W;
  m.goal_W = sortie.takeoff_W;
  m.returns = true;
  if (given) {
    keys.start =
        locate(s.source(), r.sequence("takeoff_points")[static_cast<std::size_t>(sortie.takeoff)]);
  }
  Eigen::AlignedBox2d region(sortie.takeoff_W.head<2>(), sortie.takeoff_W.head<2>());
  for (const Eigen::Vector3d& p_W : sortiePass(m.stretch, sortie)) region.extend(p_W.head<2>());
  region.min().array() -= kSortieMargin_m;
  region.max().array() += kSortieMargin_m;
  sc.world = cropWorld(sc.world, region);
}

// The scenario of `root` (overrides applied) read from `source`; `known`, when given, is a
// world already loaded, used instead of loading its file again when the scenario names it.
// `loaded`, when given, receives the world as loaded (before a sortie crops it); `keys`, where
// the mission's keys were written.
Scenario readScenario(const YAML::Node& root, const YamlSource& source, const World* known,
                      World* loaded, MissionKeys& keys) {
  keys = {};
  const std::string& path = source.file;
  const MapReader s(topSection(root, source, "scenario"), "scenario", source);
  Scenario sc;
  sc.file = path;
  sc.name = s.requiredString("name");
  const YamlValue world_value = s.required("world");
  const std::string world_path = resolveRelative(path, readString(source, world_value));
  if (known && known->file == world_path) {
    sc.world = *known;
  } else {
    std::error_code ec;  // a symlink loop or an unreadable folder is a path error too
    const std::filesystem::file_status status = std::filesystem::status(world_path, ec);
    if (!std::filesystem::exists(status)) {
      failAt(source, world_value,
             "world file '" + world_path + "' not found" + (ec ? " (" + ec.message() + ")" : ""));
    }
    if (!std::filesystem::is_regular_file(status)) {
      failAt(source, world_value, "world file '" + world_path + "' is not a regular file");
    }
    sc.world = loadWorld(world_path, source.options);  // its errors name the world file
  }
  VehicleParams design;
  sc.vehicle = readVehicle(s, design);
  sc.mission = readMission(s, sc.world, sc.vehicle, keys);
  sc.planner = readPlanner(s);
  sc.trajectory = readTrajectory(s);
  sc.controller = readController(s, design);
  sc.sim = readSim(s);
  sc.disturbances = readDisturbances(s, sc.world, sc.sim.physics_hz);
  if (sc.sim.save_map && !sc.disturbances.sensors.range) {
    const MapReader sim = s.map("sim");
    sim.fail(sim.value("save_map"),
             "the map is built from a range sensor: add disturbances.sensors.range, or set "
             "save_map: false");
  }
  sc.success = readSuccess(s);
  for (Waypoint& w : sc.mission.waypoints) {
    if (std::isnan(w.tolerance_m)) w.tolerance_m = sc.success.goal_tolerance_m;
  }
  sc.monte_carlo = readMonteCarlo(s, sc.world);
  sc.replanning = readReplanning(s, sc.sim, sc.mission, sc.disturbances.sensors.range.has_value());
  readInspection(s, sc);
  if (loaded != nullptr) *loaded = sc.world;
  resolveSorties(s, sc, keys);
  checkConsistency(s, sc);
  checkFlightCost(s, sc);
  checkInspectionCost(s, sc);
  // Last: the grid's cost depends on the sensors and re-planning too. Nothing before allocates it.
  checkPlannerCost(s, sc);
  return sc;
}

}  // namespace

// yaml-cpp's Clone() drops every node's position, and errors must still name the line, so
// a run parses the file's text kept here (about 0.1 ms for a shipped scenario): no file is
// read twice, and a file edited while a batch runs cannot change its runs.
struct ScenarioDocument::Impl {
  YamlSource source;
  std::string text;  // the file as read
  Scenario base;
  MissionKeys keys;  // base's
  World world;  // as loaded, whole (a sortie's scenario flies a part of it)
};

ScenarioDocument::ScenarioDocument(const std::string& path, const std::vector<Override>& overrides,
                                   const LoadOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = {path, overrides, options};
  impl_->text = readYamlText(path, options);
  YAML::Node root = parseYaml(path, impl_->text);
  applyOverrides(root, "scenario", impl_->source);
  impl_->base = readScenario(root, impl_->source, nullptr, &impl_->world, impl_->keys);
}

ScenarioDocument::ScenarioDocument(const ScenarioDocument& document,
                                   const std::vector<Override>& overrides)
    : impl_(std::make_unique<Impl>()) {
  impl_->source = {document.impl_->source.file, overrides, document.impl_->source.options};
  impl_->text = document.impl_->text;
  YAML::Node root = parseYaml(impl_->source.file, impl_->text);
  applyOverrides(root, "scenario", impl_->source);
  impl_->base =
      readScenario(root, impl_->source, &document.impl_->world, &impl_->world, impl_->keys);
}

ScenarioDocument::~ScenarioDocument() = default;

const Scenario& ScenarioDocument::base() const { return impl_->base; }

const MissionKeys& ScenarioDocument::missionKeys() const { return impl_->keys; }

Scenario ScenarioDocument::instantiate(const std::vector<Override>& extra,
                                       MissionKeys* keys) const {
  YamlSource source = impl_->source;
  source.overrides.insert(source.overrides.end(), extra.begin(), extra.end());
  YAML::Node root = parseYaml(source.file, impl_->text);
  applyOverrides(root, "scenario", source);
  MissionKeys located;
  return readScenario(root, source, &impl_->world, nullptr, keys != nullptr ? *keys : located);
}

namespace {

// The components of a --set path below `scenario:`.
std::vector<std::string> scenarioPath(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream text(key);
  for (std::string part; std::getline(text, part, '.');) parts.push_back(part);
  if (!parts.empty() && parts.front() == "scenario") parts.erase(parts.begin());
  return parts;
}

// The child of a map by key or of a sequence by index; undefined when there is none.
YAML::Node childOf(const YAML::Node& node, const std::string& part) {
  if (node.IsSequence()) {
    std::size_t index = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
    if (ec != std::errc() || end != part.data() + part.size() || index >= node.size()) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return node[index];
  }
  if (node.IsMap() && node[part]) return node[part];
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

std::optional<std::string> ScenarioDocument::scalar(const std::string& key) const {
  YAML::Node root = parseYaml(impl_->source.file, impl_->text);
  applyOverrides(root, "scenario", impl_->source);
  YAML::Node node = root["scenario"];
  for (const std::string& part : scenarioPath(key)) {
    YAML::Node child = childOf(node, part);
    if (!child.IsDefined()) return std::nullopt;
    node.reset(child);  // reset: `node = child` would assign the child's value into the tree
  }
  if (!node.IsScalar()) return std::nullopt;
  return node.Scalar();
}

std::string ScenarioDocument::fragment(const std::vector<Override>& values) const {
  YamlSource source = impl_->source;
  source.overrides.insert(source.overrides.end(), values.begin(), values.end());
  YAML::Node root = parseYaml(source.file, impl_->text);
  applyOverrides(root, "scenario", source);
  YAML::Node out(YAML::NodeType::Map);
  for (const Override& value : values) {
    YAML::Node document = root["scenario"];
    YAML::Node into = out;
    const std::vector<std::string> parts = scenarioPath(value.key);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      YAML::Node child = childOf(document, parts[i]);
      if (!child.IsDefined()) break;
      if (i + 1 == parts.size() || child.IsSequence()) {
        into[parts[i]] = YAML::Clone(child);
        break;
      }
      if (!into[parts[i]].IsMap()) into[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = into[parts[i]];
      into.reset(next);
      document.reset(child);
    }
  }
  YAML::Emitter emitter;
  emitter.SetSeqFormat(YAML::Flow);
  emitter << out;
  return std::string(emitter.c_str()) + "\n";
}

Scenario loadScenario(const std::string& path, const std::vector<Override>& overrides,
                      const LoadOptions& options) {
  return ScenarioDocument(path, overrides, options).base();
}

bool isWorldFile(const std::string& path, const LoadOptions& options) {
  const YAML::Node root = loadYamlFile(path, options);
  return root.IsMap() && root["world"].IsDefined() && !root["scenario"].IsDefined();
}

}  // namespace uavsim::sim
