// The key tables of scenario and world files (key_tables.h). One row per key: name, type, unit,
// default, limits, what it does. A key added to a loader is added here, or the loader refuses it;
// then `tools/format_reference.py --write` regenerates docs/format.md and the schema.
#include "sim/scenario/key_tables.h"

#include <array>
#include <string>

#include "control/controller_presets.h"
#include "sim/scenario/planner_types.h"

namespace uavsim::sim {
namespace {

using T = KeyType;
constexpr bool kRequired = true;

// ---- Scenario files -----------------------------------------------------------------------

constexpr KeySpec kScenario[] = {
    {"name", T::kName, "", "", "",
     "the scenario's name: it names the output folder and the reports", kRequired},
    {"world", T::kPath, "", "", "", "the world file the scenario flies in", kRequired},
    {"vehicle", T::kMap, "", "", "", "the airframe: a preset and any of its fields"},
    {"mission", T::kMap, "", "", "",
     "what to fly: a goto, a line inspection, a landing, waypoints or a patrol", kRequired},
    {"planner", T::kMap, "", "", "", "the global planner and its grid"},
    {"trajectory", T::kMap, "", "", "", "how the planned path becomes a timed reference"},
    {"controller", T::kMap, "", "", "", "the flight controller, its estimator and reactive layer"},
    {"disturbances", T::kMap, "", "", "", "wind, sensors and moving obstacles"},
    {"sim", T::kMap, "", "", "", "rates, duration, seed and optional outputs of the simulation"},
    {"success", T::kMap, "", "", "", "when a run counts as a success"},
    {"monte_carlo", T::kMap, "", "", "", "a batch: runs, base seed, variations, random obstacles"},
    {"replanning", T::kMap, "", "", "", "re-planning in flight on the online map"},
    {"inspection", T::kMap, "", "", "",
     "when a camera's view of a target counts as seen (docs/inspection.md); needs a camera"},
};

constexpr KeySpec kVehicle[] = {
    {"preset", T::kString, "", "f450", "f450, hummingbird, crazyflie, x500 or a FILE.yaml",
     "the airframe every other key starts from, and the default gains' design: a named preset "
     "or a preset file (docs/vehicle.md)"},
    {"mass", T::kNumber, "kg", "2.5", "> 0", ""},
    {"arm_length", T::kNumber, "m", "0.225", "> 0", "centre of mass to each rotor hub"},
    {"inertia", T::kVec3, "kg m^2", "[0.0152, 0.0152, 0.027]", "> 0",
     "principal moments [Ixx, Iyy, Izz]; each at most the sum of the other two"},
    {"kf", T::kNumber, "N/(rad/s)^2", "1.25e-05", "> 0", "rotor thrust T = kf w^2"},
    {"km", T::kNumber, "N m/(rad/s)^2", "2e-07", "> 0", "rotor drag torque Q = km w^2"},
    {"motor_tau", T::kNumberOrPair, "s", "[0.03, 0.05]", "> 0",
     "first-order rotor speed lag: one time constant, or [spin_up, spin_down]"},
    {"max_rotor_thrust", T::kNumber, "N", "15", "> 0",
     "the thrust of one rotor at full speed; four of them must exceed the weight"},
    {"min_rotor_thrust", T::kNumber, "N", "0", ">= 0",
     "idle thrust of one rotor; below max_rotor_thrust, four of them below the weight"},
    {"drag", T::kVec3, "N/(m/s)^2", "[0.1, 0.1, 0.15]", ">= 0",
     "quadratic body drag per body axis [cx, cy, cz]"},
    {"collision_radius", T::kNumber, "m", "0.36", "> 0",
     "the sphere about the centre of mass that clearance and collisions use"},
    {"rotor_radius", T::kNumber, "m", "0.127", ">= 0", "sets the ground effect; 0 turns it off"},
    {"avionics_power", T::kNumber, "W", "15", ">= 0",
     "constant electrical load added to the energy metric"},
    {"rotor_inertia", T::kNumber, "kg m^2", "6.4e-05", ">= 0",
     "of one rotor with its motor bell: gyroscopic and reaction torques; 0 drops both"},
    {"aero", T::kMap, "", "", "", "rotor aerodynamics (docs/vehicle.md)"},
    {"battery", T::kNoneOrMap, "", "a 4S 5000 mAh pack", "",
     "the pack (Tremblay-Dessaint discharge); none: no battery model, no `battery` failure"},
    {"payload", T::kMap, "", "", "", "what the vehicle carries: a camera"},
};

constexpr KeySpec kVehiclePayload[] = {
    {"camera", T::kMap, "", "none", "",
     "a camera whose frames score the inspection (docs/inspection.md); absent: no camera"},
};

constexpr KeySpec kCamera[] = {
    {"resolution", T::kPair, "px", "[5184, 3888]", "integers in [1, 100000]",
     "[width, height]: 20 MP, the zoom camera of DJI's Zenmuse H20"},
    {"hfov_deg", T::kNumber, "deg", "30.54", "(0, 180)",
     "horizontal field of view: the H20 zoom at 2x (13.66 mm on its 7.46 mm wide sensor)"},
    {"rate_hz", T::kNumber, "Hz", "2", "[0.001, 1000]",
     "frames per second (to the millihertz), at most sim.physics_hz"},
    {"exposure_s", T::kNumber, "s", "0.00025", "(0, 1]", "of a frame: what motion blur spans"},
    {"mount", T::kEnum, "", "gimbal", "gimbal | fixed",
     "gimbal: stabilised, pointed by gimbal.point_at; fixed: turns with the body"},
    {"rpy_deg", T::kVec3, "deg", "[0, 0, 0]", "",
     "the camera's axes (x along the optical axis) in the body, z-y-x: a fixed mount's "
     "orientation; the gimbal's start (pitch > 0 looks down)"},
    {"gimbal", T::kMap, "", "", "", "the 3-axis gimbal (mount: gimbal)"},
};

constexpr KeySpec kGimbal[] = {
    {"pitch_limits_deg", T::kPair, "deg", "[-30, 90]", "[-90, 90], lowest first",
     "of the optical axis below the horizon (90: straight down)"},
    {"rate_limit_dps", T::kNumber, "deg/s", "90", "> 0", "of yaw and of pitch"},
    {"point_at", T::kEnum, "", "mission",
     "mission | conductors | nearest_target | along_track | nearest_unseen",
     "mission: conductors on inspect_line, nearest_unseen on inspect_tower, else nearest_target; "
     "conductors: every conductor in reach, in turn; nearest_target: the nearest target sample at "
     "each frame; along_track: the direction of flight at rpy_deg's pitch; nearest_unseen: the "
     "nearest sample no frame has seen yet that the next frame's position could resolve (range, "
     "incidence, GSD, pitch limits), else the nearest unseen"},
};

constexpr KeySpec kInspection[] = {
    {"gsd_mm", T::kNumber, "mm", "3", "> 0",
     "the largest ground sampling distance (a pixel's footprint on the target) that counts"},
    {"max_incidence_deg", T::kNumber, "deg", "60", "[0, 90]",
     "the largest angle between the view ray and the surface's normal that counts"},
    {"max_blur_px", T::kNumber, "px", "1", "> 0",
     "the largest motion blur (image speed x exposure) that counts"},
};

constexpr KeySpec kVehicleAero[] = {
    {"model", T::kEnum, "", "full", "full | body_drag_only",
     "full: the four rotor terms below; body_drag_only: body drag alone"},
    {"rotor_drag", T::kNumber, "N/(rad/s m/s)", "0.000244", ">= 0",
     "H-force k_d: F = -k_d w v_perp per rotor"},
    {"induced_inflow", T::kNumber, "N/(rad/s m/s)", "0.000475", ">= 0",
     "k_z: dT = -k_z w v_z per rotor"},
    {"translational_lift", T::kNumber, "N/(m/s)^2", "0.00547", ">= 0",
     "k_h: dT = +k_h |v_perp|^2 per rotor"},
    {"flapping", T::kNumber, "N m/(rad/s m/s)", "7.3e-06", ">= 0",
     "blade flapping k_flap: M = -k_flap w (e_z x v) per rotor"},
};

constexpr KeySpec kVehicleBattery[] = {
    {"cells", T::kInteger, "", "4", "[1, 100]", "cells in series"},
    {"capacity_mah", T::kNumber, "mAh", "5000", "> 0", "rated charge"},
    {"internal_resistance", T::kNumber, "ohm", "0.02", ">= 0", "of the whole pack"},
    {"cutoff_cell_voltage", T::kNumber, "V", "3.3", "> 0",
     "under load; below it the flight ends as `battery`"},
    {"full_cell_voltage", T::kNumber, "V", "4.2", "> 0", "a full cell, at rest"},
    {"exp_cell_voltage", T::kNumber, "V", "3.95", "> 0", "the end of the exponential zone"},
    {"exp_capacity_fraction", T::kNumber, "", "0.05", "(0, 1)",
     "the charge drawn at the end of the exponential zone, a fraction of the capacity"},
    {"nominal_cell_voltage", T::kNumber, "V", "3.7", "> 0", "the end of the nominal zone"},
    {"nominal_capacity_fraction", T::kNumber, "", "0.8", "(0, 1)",
     "the charge drawn at the end of the nominal zone, a fraction of the capacity"},
    {"rated_current", T::kNumber, "A", "5", "> 0",
     "the discharge current the three voltage points are given at"},
    {"motor_efficiency", T::kNumber, "", "0.8", "(0, 1]",
     "shaft power / electrical power into the motor"},
    {"esc_efficiency", T::kNumber, "", "0.95", "(0, 1]", "power into the motor / power drawn"},
};

constexpr KeySpec kMission[] = {
    {"type", T::kEnum, "", "", "goto | inspect_line | land | waypoints | patrol | inspect_tower",
     "", kRequired},
    {"start", T::kVec3, "m", "", "",
     "where the vehicle starts, at rest: inside the bounds, clear of the ground and obstacles",
     kRequired},
    {"goal", T::kVec3, "m", "", "", "where a goto ends: inside the bounds, clear of obstacles",
     kRequired, "type=goto"},
    {"line", T::kString, "", "", "",
     "the world's power line to fly beside (one span); this or `circuit` / `from_tower` and "
     "`to_tower` (a stretch) is required",
     false, "type=inspect_line"},
    {"standoff", T::kNumber, "m", "5; inspect_tower: from the camera", "> 0",
     "inspect_line: horizontally beyond the outermost conductor on the start's side; "
     "inspect_tower: horizontally outside the tower's section at each level, by default "
     "gsd_mm x focal_px x sin(2 max_incidence_deg) / 4, at least twice safety_radius + vehicle "
     "radius (docs/inspection.md, \"Inspecting a tower\")",
     false, "type=inspect_line|inspect_tower"},
    {"tower", T::kName, "", "", "",
     "the world's tower (an object of class tower) to fly round, from `start` and back "
     "(docs/inspection.md, \"Inspecting a tower\")",
     kRequired, "type=inspect_tower"},
    {"height_offset", T::kNumber, "m", "2", "", "above the conductor, following the sag", false,
     "type=inspect_line"},
    {"circuit", T::kString, "", "", "",
     "a stretch: the spans of the power lines of this `circuit`, in order (docs/osm.md)", false,
     "type=inspect_line"},
    {"from_tower", T::kString, "", "", "",
     "a stretch: its first tower (a `tower` object on the circuit); with `to_tower`", false,
     "type=inspect_line"},
    {"to_tower", T::kString, "", "", "", "a stretch: its last tower", false, "type=inspect_line"},
    {"takeoff_points", T::kPoints, "m", "[start]", "",
     "a stretch: where sorties take off and land; each sortie from the one that costs it least",
     false, "type=inspect_line"},
    {"reserve_pct", T::kNumber, "%", "20", "[0, 100)",
     "a stretch: of the battery's endurance energy each sortie leaves unused", false,
     "type=inspect_line"},
    {"sortie", T::kIntegerOrAll, "", "1", "[1, 1000000]",
     "a stretch: the sortie flown (uavsim plan lists them), or `all`: a batch's run i flies "
     "sortie i mod N + 1",
     false, "type=inspect_line"},
    {"pad", T::kName, "", "", "", "the world's landing pad to land on", kRequired, "type=land"},
    {"approach_height", T::kNumber, "m", "3", "(0, 1000]",
     "of the approach point above the pad's top (lowered under an overhang)", false, "type=land"},
    {"descent_speed", T::kNumber, "m/s", "0.25", "(0, 5]", "of the final descent onto the pad",
     false, "type=land"},
    {"waypoints", T::kList, "", "", "1 to 1000",
     "waypoints and patrol (required there): the points flown in order from `start`, each leg "
     "planned around obstacles (docs/planning.md, \"Waypoints and patrols\")"},
    {"repeat", T::kIntegerOrUntilReserve, "", "1", "[1, 10000]",
     "patrol: the laps of the waypoints (those that can begin within `sim.max_time` are "
     "planned: docs/planning.md, \"Waypoints and patrols\"), or until_reserve: laps until the "
     "charge falls to `return_home_pct`; then back to `start`",
     false, "type=patrol"},
    {"return_home_pct", T::kNumber, "%", "none (until_reserve: 30)", "(0, 100)",
     "with a battery: at this charge the rest of the mission is abandoned and the vehicle flies "
     "back to `start` and hovers there"},
    {"initial", T::kMap, "", "", "",
     "the state the flight starts in at `start` (default at rest, level)"},
};

constexpr KeySpec kWaypoint[] = {
    {"p", T::kVec3, "m", "", "", "inside the bounds, clear of obstacles like a goto's goal",
     kRequired},
    {"yaw_deg", T::kNumber, "deg", "the arrival heading", "[-360, 360]",
     "faced while dwelling there (a stop), and the next leg starts from it"},
    {"speed_mps", T::kNumber, "m/s", "trajectory.max_speed", "> 0",
     "the top speed of the leg to it and through it (at most trajectory.max_speed)"},
    {"dwell_s", T::kNumber, "s", "0", ">= 0",
     "held there at rest before the next leg; 0 (and no yaw_deg, not the last): flown through "
     "(docs/planning.md, \"Waypoints and patrols\")"},
    {"tolerance_m", T::kNumber, "m", "success.goal_tolerance", "> 0",
     "reached when the vehicle comes this close"},
};

constexpr KeySpec kInitialState[] = {
    {"velocity", T::kVec3, "m/s", "[0, 0, 0]", "", "world frame"},
    {"rpy_deg", T::kVec3, "deg", "[0, 0, 0]", "[-180, 180]", "roll, pitch, yaw (Z-Y-X)"},
    {"rates", T::kVec3, "deg/s", "[0, 0, 0]", "", "body rates p, q, r"},
};

constexpr KeySpec kPlanner[] = {
    {"type", T::kEnum, "", "astar", kChoices<kPlanners>, "the global planner (docs/planning.md)"},
    {"resolution", T::kNumber, "m", "1", "> 0", "the grid's cell"},
    {"safety_radius", T::kNumber, "m", "1", ">= 0",
     "obstacles are inflated by this plus the vehicle's collision radius"},
    {"search", T::kEnum, "", "jps", "jps | astar",
     "how type astar searches: jump point search (26 neighbours) or plain A*; the same cost"},
    {"astar", T::kMap, "", "", "", "A*'s options"},
    {"apf_aco", T::kMap, "", "", "",
     "the potential-field ant colony's options (also read by apf and aco)"},
    {"ompl", T::kMap, "", "", "", "the sampling planners' options"},
};

constexpr KeySpec kPlannerAstar[] = {
    {"connectivity", T::kInteger, "", "26", "6 | 18 | 26", "neighbours of a cell"},
    {"heuristic", T::kEnum, "", "octile", "octile | euclidean", ""},
};

constexpr KeySpec kPlannerApfAco[] = {
    {"ants", T::kInteger, "", "30", "[1, 100000]", "ants per iteration"},
    {"iterations", T::kInteger, "", "60", "[1, 1000000]", "at most; ants x iterations at most 1e6"},
    {"stall_iterations", T::kInteger, "", "15", "[1, 1000000]",
     "the colony stops after this many iterations without a better path"},
    {"alpha", T::kNumber, "", "1", ">= 0", "weight of the pheromone"},
    {"beta", T::kNumber, "", "3", ">= 0", "weight of the distance heuristic"},
    {"gamma", T::kNumber, "", "2", ">= 0", "weight of the field heuristic (0: plain colony)"},
    {"rho", T::kNumber, "", "0.4", "(0, 1]", "pheromone evaporation per iteration"},
    {"q", T::kNumber, "", "100", "> 0", "pheromone deposit constant"},
    {"omega", T::kNumber, "", "1", ">= 0", "weight of clearance in a path's quality"},
    {"repulsion_radius", T::kNumber, "m", "1.5", "> 0",
     "the repulsive field's reach from obstacles"},
    {"field_heuristic", T::kEnum, "", "intent", "intent | literal",
     "the study's stated intent, or its formula as written (docs/planning.md)"},
};

constexpr KeySpec kPlannerOmpl[] = {
    {"time_limit", T::kNumber, "s", "10", "(0, 3600]", "a plan stops at this or its iterations"},
    {"iterations", T::kInteger, "", "3000", "[0, 1000000000]",
     "the search's iteration budget (0: none, the time limit alone)"},
    {"range", T::kNumber, "m", "0", ">= 0",
     "the longest tree edge of RRT*, Informed RRT*, RRT-Connect (0: OMPL's default)"},
    {"goal_bias", T::kNumber, "", "0.05", "[0, 1]", "share of samples drawn at the goal"},
    {"objective", T::kEnum, "", "length", "length | length_clearance",
     "what the planners minimise"},
    {"clearance_weight", T::kNumber, "m", "1", ">= 0", "of length_clearance"},
    {"motion_resolution", T::kNumber, "m", "0.05", "(0, the inflated vehicle's radius]",
     "the smallest step of a motion check (it steps by the clearance above this)"},
};

constexpr KeySpec kTrajectory[] = {
    {"smoothing", T::kEnum, "", "bspline", "bspline | none",
     "bspline: a cubic B-spline keeping the path's clearance; none: segments flown rest to rest"},
    {"max_speed", T::kNumber, "m/s", "3", "> 0", ""},
    {"max_accel", T::kNumber, "m/s^2", "2", "> 0", "lateral acceleration included"},
    {"max_jerk", T::kNumber, "m/s^3", "5", "> 0", ""},
};

constexpr KeySpec kController[] = {
    {"preset", T::kEnum, "", "cascade", kChoices<control::kControllerPresets>,
     "cascade: the cascaded PID with the vehicle's drag model and a disturbance observer; "
     "paper_pid: the inspection study's Table 2; mpc: a linear MPC over the cascade's inner "
     "loops; indi: incremental nonlinear dynamic inversion (docs/control.md)"},
    {"estimator", T::kEnum, "", "truth", "truth | ekf",
     "what the controller is given: the true state, or the EKF's fusion of IMU and GPS"},
    {"reactive", T::kBoolean, "", "true", "",
     "the reactive layer that dodges moving obstacles (with dynamic obstacles only)"},
    {"avoidance", T::kMap, "", "", "", "the reactive layer's parameters"},
    {"position", T::kMap, "", "", "", "position loop gains (over the preset's)"},
    {"attitude", T::kMap, "", "", "", "attitude loop gains (over the preset's)"},
    {"rate", T::kMap, "", "", "", "body-rate loop gains (over the preset's)"},
    {"max_tilt_deg", T::kNumber, "deg", "34.3774677078494", "(0, 90)",
     "the largest tilt the position loop commands (0.6 rad)"},
    {"mpc", T::kMap, "", "", "", "the MPC's parameters", false, "preset=mpc"},
    {"indi", T::kMap, "", "", "", "INDI's parameters", false, "preset=indi"},
    {"feedforward", T::kMap, "", "", "", "which model terms are fed forward"},
    {"disturbance_observer", T::kMap, "", "", "",
     "the estimate of the external force and the air (cascade, mpc's inner loops)"},
    {"integral_budget", T::kBoolean, "", "true", "",
     "the position integral keeps within the tilt and thrust the disturbance estimate leaves "
     "(false: within position.integral_limit only); paper_pid: false"},
    {"final_descent", T::kMap, "", "", "",
     "the position loop's gains in a landing's final descent (over the preset's schedule)"},
};

constexpr KeySpec kFeedforward[] = {
    {"drag", T::kBoolean, "", "true", "",
     "the drag model at the reference's velocity relative to the estimated air, in the thrust, "
     "attitude and moment (the MPC: in its prediction); paper_pid: false"},
    {"rates", T::kBoolean, "", "true", "",
     "body rates and angular acceleration from the reference's jerk and snap; paper_pid: false"},
};

constexpr KeySpec kDisturbanceObserver[] = {
    {"enabled", T::kBoolean, "", "true", "", "paper_pid: false"},
    {"force_time_constant", T::kNumber, "s", "0.02", "> 0",
     "of the low-pass of the force the model misses"},
    {"moment_time_constant", T::kNumber, "s", "0.05", "> 0", "the same for the moment"},
    {"wind_time_constant", T::kNumber, "s", "1", "> 0",
     "how fast the air estimate explains the horizontal force the model misses"},
};

constexpr KeySpec kIndi[] = {
    {"filter_cutoff_hz", T::kNumber, "Hz", "20", "> 0",
     "of the second-order Butterworth filters on the accelerometer, gyro and actuator model "
     "(above 0.45 of the control rate: taken as that)"},
};

// The cascade preset's gains; paper_pid replaces the position loop and the yaw angle loop
// (docs/control.md).
constexpr KeySpec kPositionLoop[] = {
    {"kp", T::kVec3, "1/s^2", "[4.5, 4.5, 4.5]", ">= 0", "per axis; paper_pid: [1.5, 1.5, 2]"},
    {"ki", T::kVec3, "1/s^3", "[0, 0, 0]", ">= 0",
     "none: the disturbance observer takes the steady force; paper_pid: [0.1, 0.1, 0.2]"},
    {"kd", T::kVec3, "1/s", "[4.5, 4.5, 4.5]", ">= 0", "paper_pid: [0.5, 0.5, 0.7]"},
    {"integral_limit", T::kVec3, "m/s^2", "[1e9, 1e9, 1e9]", ">= 0",
     "none: the tilt and thrust budget bounds it (integral_budget); paper_pid: [1, 1, 1]"},
    {"output_limit", T::kVec3, "m/s^2", "[6, 6, 6]", ">= 0", ""},
    {"derivative_cutoff_hz", T::kNumber, "Hz", "50", "> 0",
     "unused: the derivative is the measured velocity's"},
};
// The cascade's precision-landing schedule: the position loop's, stiffer.
constexpr KeySpec kFinalDescentLoop[] = {
    {"kp", T::kVec3, "1/s^2", "[16, 16, 30]", ">= 0", "paper_pid: its position loop's"},
    {"ki", T::kVec3, "1/s^3", "[0, 0, 0]", ">= 0", ""},
    {"kd", T::kVec3, "1/s", "[8, 8, 12]", ">= 0", ""},
    {"integral_limit", T::kVec3, "m/s^2", "[1e9, 1e9, 1e9]", ">= 0", ""},
    {"output_limit", T::kVec3, "m/s^2", "[6, 6, 6]", ">= 0", ""},
    {"derivative_cutoff_hz", T::kNumber, "Hz", "50", "> 0",
     "unused: the derivative is the measured velocity's"},
};
constexpr KeySpec kAttitudeLoop[] = {
    {"kp", T::kVec3, "1/s", "[10, 10, 4]", ">= 0", "roll, pitch, yaw; paper_pid's yaw: 0.8"},
    {"ki", T::kVec3, "1/s^2", "[0, 0, 0]", ">= 0", "paper_pid's yaw: 0.05"},
    {"kd", T::kVec3, "", "[0, 0, 0]", ">= 0", "paper_pid's yaw: 0.3"},
    {"integral_limit", T::kVec3, "rad/s", "[0, 0, 0]", ">= 0",
     "0: no integral; paper_pid's yaw: 0.5"},
    {"output_limit", T::kVec3, "rad/s", "[5, 5, 2]", ">= 0", ""},
    {"derivative_cutoff_hz", T::kNumber, "Hz", "50", "> 0",
     "unused: the derivative is the measured rate's"},
};
constexpr KeySpec kRateLoop[] = {
    {"kp", T::kVec3, "1/s", "[60, 60, 12]", ">= 0", "roll, pitch, yaw"},
    {"ki", T::kVec3, "1/s^2", "[2, 2, 1]", ">= 0", ""},
    {"kd", T::kVec3, "", "[0.8, 0.8, 0]", ">= 0", "on the filtered gyro"},
    {"integral_limit", T::kVec3, "rad/s^2", "[10, 10, 2]", ">= 0", ""},
    {"output_limit", T::kVec3, "rad/s^2", "[200, 200, 10]", ">= 0", ""},
    {"derivative_cutoff_hz", T::kNumber, "Hz", "30", "> 0",
     "of the gyro's derivative filter; .inf: none (a plain backward difference)"},
};

constexpr KeySpec kAvoidance[] = {
    {"safety_radius", T::kNumber, "m", "2", ">= 0",
     "a moving obstacle predicted within this (surface to surface) is dodged; 0: contact only"},
    {"horizon", T::kNumber, "s", "2", "> 0", "how far ahead closest approaches are predicted"},
    {"max_offset", T::kNumber, "m", "4", "> 0", "of the summed desired offset"},
    {"max_speed", T::kNumber, "m/s", "4", "> 0", "of the applied offset"},
    {"max_accel", T::kNumber, "m/s^2", "6", "> 0", "of the applied offset"},
    {"vertical", T::kBoolean, "", "true", "", "a dodge may climb or dive; false keeps it level"},
};

constexpr KeySpec kMpc[] = {
    {"horizon_steps", T::kInteger, "", "10", "[1, 100]", ""},
    {"step", T::kNumber, "s", "0.15", "> 0", "of the prediction"},
    {"solve_hz", T::kNumber, "Hz", "50", "(0, 10000]",
     "how often the QP is solved (at most once per control step)"},
    {"max_climb_speed", T::kNumber, "m/s", "3", "> 0", ""},
    {"max_descent_speed", T::kNumber, "m/s", "2", "> 0", ""},
    {"max_vertical_accel", T::kNumber, "m/s^2", "5", "> 0",
     "at most 0.8 (4 max_rotor_thrust / mass - g) of the preset by default"},
};

constexpr KeySpec kDisturbances[] = {
    {"wind", T::kMap, "", "", "", "mean wind with shear, turbulence and gusts"},
    {"sensors", T::kMap, "", "", "", "GPS, IMU, obstacle sensor, range sensor"},
    {"dynamic_obstacles", T::kList, "", "", "",
     "birds and ground vehicles the planner does not see"},
};

constexpr KeySpec kWind[] = {
    {"mean", T::kVec3, "m/s", "[0, 0, 0]", "", "at reference_height"},
    {"reference_height", T::kNumber, "m", "10", "> 0", ""},
    {"shear_exponent", T::kNumber, "", "0.142857142857143", "[0, 1]",
     "power-law shear (h / reference_height)^exponent; 1/7 is the neutral atmosphere, 0 none"},
    {"turbulence", T::kEnumOrMap, "", "none", "none | light | moderate | severe",
     "Dryden (MIL-F-8785C low altitude), or explicit {sigma, length}"},
    {"gusts", T::kList, "", "", "", "discrete 1-cosine gusts"},
};

constexpr KeySpec kTurbulence[] = {
    {"sigma", T::kVec3, "m/s", "", "> 0", "[su, sv, sw]", kRequired},
    {"length", T::kVec3, "m", "", "> 0", "scale lengths [Lu, Lv, Lw]", kRequired},
};

constexpr KeySpec kGust[] = {
    {"start", T::kNumber, "s", "", ">= 0", "", kRequired},
    {"duration", T::kNumber, "s", "", "> 0", "", kRequired},
    {"amplitude", T::kVec3, "m/s", "", "", "the peak", kRequired},
};

constexpr KeySpec kSensors[] = {
    {"preset", T::kEnum, "", "gps", "gps | visual",
     "visual: a camera-based position fix in place of the GPS (docs/sensing.md)"},
    {"gps", T::kMap, "", "", "", "the GPS (read under either preset)"},
    {"visual", T::kMap, "", "", "", "the camera's fixes", false, "preset=visual"},
    {"imu", T::kMap, "", "", "", "the IMU"},
    {"obstacles", T::kMap, "", "", "", "the obstacle sensor that tracks moving obstacles"},
    {"range", T::kMap, "", "", "",
     "a lidar or depth camera feeding the online map (left out: none)"},
};

constexpr KeySpec kGps[] = {
    {"sigma", T::kNumber, "m", "0", ">= 0", "noise per axis, one fix"},
    {"rate_hz", T::kNumber, "Hz", "10", "(0, sim.physics_hz]", ""},
    {"latency", T::kNumber, "s", "0", "[0, 1]",
     "a fix is delivered this long after it is measured (the EKF keeps 1 s to fuse it in)"},
    {"bias_walk", T::kNumber, "m/sqrt(s)", "0", ">= 0", "random walk of the bias"},
};

constexpr KeySpec kVisual[] = {
    {"rate_hz", T::kNumber, "Hz", "25", "(0, sim.physics_hz]", "frames with a pose"},
    {"latency", T::kNumber, "s", "0.08", "[0, 1]", "exposure to estimate"},
    {"sigma", T::kNumber, "m", "0.02", ">= 0", "noise at zero range, per axis"},
    {"sigma_per_m", T::kNumber, "", "0.01", ">= 0", "noise growth per metre of height"},
    {"dropout", T::kNumber, "", "0.05", "[0, 1)", "probability that a frame starts an outage"},
    {"dropout_mean_frames", T::kNumber, "", "4", ">= 1", "mean outage, in frames"},
};

constexpr KeySpec kImu[] = {
    {"rate_hz", T::kNumber, "Hz", "500", "(0, sim.physics_hz]", ""},
    {"gyro_noise", T::kNumber, "rad/s", "0", ">= 0", "standard deviation of one sample"},
    {"accel_noise", T::kNumber, "m/s^2", "0", ">= 0", "standard deviation of one sample"},
    {"gyro_bias_walk", T::kNumber, "rad/s/sqrt(s)", "0", ">= 0", ""},
    {"accel_bias_walk", T::kNumber, "m/s^2/sqrt(s)", "0", ">= 0", ""},
};

constexpr KeySpec kObstacleSensor[] = {
    {"range", T::kNumber, "m", "15", "> 0", "an obstacle is seen within this"},
    {"sigma", T::kNumber, "m", "0.05", ">= 0", "noise per axis"},
    {"rate_hz", T::kNumber, "Hz", "20", "(0, sim.physics_hz]", ""},
};

constexpr KeySpec kRange[] = {
    {"type", T::kEnum, "", "", "lidar | depth", "the defaults below are the type's", kRequired},
    {"preset", T::kEnum, "", "", "vlp16 | d435",
     "a real sensor's density, its type's (vlp16 a lidar of 16 x 1800 beams, d435 a depth camera "
     "of 640 x 480 pixels, both discretize: true); the other keys override it"},
    {"horizontal_fov_deg", T::kNumber, "deg", "lidar 360, depth 87",
     "lidar (0, 360], depth (0, 180)", "horizontal_fov before: refused, naming this"},
    {"vertical_fov_deg", T::kNumber, "deg", "lidar 30, depth 58", "lidar (0, 180], depth (0, 180)",
     "vertical_fov before: refused, naming this"},
    {"horizontal_beams", T::kInteger, "", "lidar 180, depth 64", "[1, 1000000]",
     "azimuth steps (lidar) or image columns (depth)"},
    {"vertical_beams", T::kInteger, "", "lidar 16, depth 48", "[1, 1000000]",
     "rings (lidar) or image rows (depth); beams of a scan at most 1e6"},
    {"min_range", T::kNumber, "m", "0.3", ">= 0", "nearer returns are discarded"},
    {"max_range", T::kNumber, "m", "lidar 100, depth 10", "(0, 10000]", "above min_range"},
    {"rate_hz", T::kNumber, "Hz", "lidar 10, depth 30", "(0, sim.physics_hz]", "scans or frames"},
    {"sigma", T::kNumber, "m", "lidar 0.03, depth 0.02", ">= 0", "range noise of a return"},
    {"dropout", T::kNumber, "", "0", "[0, 1)", "probability that a beam returns nothing"},
    {"beam_divergence", T::kNumber, "rad", "lidar 0.003, depth one pixel", "[0, 0.5]",
     "full angle of a beam's cone"},
    {"min_return_fraction", T::kNumber, "", "0.1", "(0, 1]",
     "of a beam's cone an object must fill to return"},
    {"discretize", T::kBoolean, "", "false (presets: true)", "",
     "the map takes one ray per distinct end cell, to its centre (OctoMap's discretised "
     "insertion)"},
    {"mount", T::kMap, "", "", "", "the sensor's pose on the body"},
};

constexpr KeySpec kMount[] = {
    {"xyz", T::kVec3, "m", "[0, 0, 0]", "", "in the body frame (FLU)"},
    {"rpy_deg", T::kVec3, "deg", "[0, 0, 0]", "", "roll, pitch, yaw; z-y-x"},
};

constexpr KeySpec kDynamicObstacle[] = {
    {"name", T::kName, "", "", "",
     "unique; must not name anything in the world (object, line, pad, ground)", kRequired},
    {"sphere", T::kMap, "", "", "", "a bird"},
    {"box", T::kMap, "", "", "", "a ground vehicle; it faces along its leg"},
    {"waypoints", T::kPoints, "m", "", "",
     "the path, each inside the bounds; a random walk takes one, its start", kRequired},
    {"random_walk", T::kMap, "", "", "", "instead of a path: legs to points drawn in a region"},
    {"speed", T::kNumber, "m/s", "1", "> 0", "along the path"},
    {"start", T::kNumber, "s", "0", ">= 0", "waits at the first waypoint until then"},
    {"loop", T::kBoolean, "", "false", "", "after the last waypoint, back to the first and on"},
};

constexpr KeySpec kSphere[] = {{"radius", T::kNumber, "m", "", "> 0", "", kRequired}};
constexpr KeySpec kBox[] = {{"size", T::kVec3, "m", "", "> 0", "[x, y, z], centred", kRequired}};
constexpr KeySpec kCylinder[] = {
    {"radius", T::kNumber, "m", "", "> 0", "", kRequired},
    {"height", T::kNumber, "m", "", "> 0", "along its local z, centred", kRequired},
};
constexpr KeySpec kRegion[] = {
    {"min", T::kVec3, "m", "", "", "inside the world's bounds", kRequired},
    {"max", T::kVec3, "m", "", "", "at least min on every axis, inside the world's bounds",
     kRequired},
};
constexpr KeySpec kRandomWalk[] = {
    {"region", T::kMap, "", "", "", "each leg ends at a point drawn uniformly in this box",
     kRequired},
};

constexpr KeySpec kSim[] = {
    {"physics_hz", T::kInteger, "Hz", "1000", "[1, 1000000]", "Bullet steps per simulated second"},
    {"control_hz", T::kInteger, "Hz", "500", "[1, physics_hz]", "a divisor of physics_hz"},
    {"log_hz", T::kInteger, "Hz", "100", "[1, physics_hz]", "rows of trajectory.csv"},
    {"clearance_hz", T::kInteger, "Hz", "100", "[min(50, physics_hz), physics_hz]",
     "exact clearance samples"},
    {"max_time", T::kNumber, "s", "120", "(0, 10000000]", "a run that has not ended times out"},
    {"seed", T::kSeed, "", "1", "",
     "every random stream of the run derives from it (--seed overrides it)"},
    {"detail_log", T::kBoolean, "", "false", "",
     "write detail.csv: the state, rotor speeds and wind at every physics step"},
    {"detail_log_hz", T::kInteger, "Hz", "physics_hz", "[1, physics_hz]",
     "detail.csv's rows: one at each step ceil(k physics_hz / detail_log_hz); needs detail_log"},
    {"save_map", T::kBoolean, "", "false", "",
     "write map.bt, the final online map (needs a range sensor)"},
};

constexpr KeySpec kSuccess[] = {
    {"goal_tolerance", T::kNumber, "m", "0.5", "> 0", "a goto settles within this of its goal"},
    {"min_clearance", T::kNumber, "m", "0.5", ">= 0", "less fails the run as `clearance`"},
    {"max_touchdown_speed", T::kNumber, "m/s", "0.5", "> 0", "faster fails a landing as `landing`"},
    {"settle_time", T::kNumber, "s", "1", ">= 0", "how long a goto must stay within the tolerance"},
};

constexpr KeySpec kMonteCarlo[] = {
    {"runs", T::kInteger, "", "100", "[1, 10000000]", "runs of the batch (--runs overrides it)"},
    {"seed", T::kSeed, "", "1", "", "the base seed of the runs' seeds (docs/batch.md)"},
    {"variations", T::kList, "", "", "", "scalars drawn anew in every run"},
    {"obstacles", T::kMap, "", "", "", "a random obstacle field, planted anew in every run"},
};

constexpr KeySpec kVariation[] = {
    {"path", T::kName, "", "", "",
     "the scalar's dotted path, as --set names it (not sim.seed; each once)", kRequired},
    {"uniform", T::kPair, "", "", "[lo, hi], lo <= hi", "drawn uniformly in [lo, hi)"},
    {"normal", T::kPair, "", "", "sigma >= 0", "[mean, sigma]"},
    {"truncate", T::kPair, "", "", "[lo, hi], lo < hi", "of a normal: redrawn until inside", false,
     "normal"},
    {"choice", T::kStrings, "", "", "at least one", "one of these, equally likely"},
};

constexpr KeySpec kRandomObstacles[] = {
    {"count", T::kInteger, "", "0", "[0, 100000]", ""},
    {"class", T::kEnum, "", "generic", "tower | tree | building | hill | generic", ""},
    {"box", T::kMap, "", "", "", ""},
    {"sphere", T::kMap, "", "", "", ""},
    {"cylinder", T::kMap, "", "", "", ""},
    {"mesh", T::kPath, "", "", "", "a mesh file (docs/meshes.md)"},
    {"scale", T::kVec3, "", "[1, 1, 1]", "> 0", "of the mesh", false, "mesh"},
    {"region", T::kMap, "", "", "", "the obstacles' origins, drawn uniformly in this box",
     kRequired},
    {"yaw_deg", T::kPair, "deg", "[0, 0]", "[lo, hi], lo <= hi", "drawn uniformly"},
    {"min_spacing", T::kNumber, "m", "0", ">= 0", "between obstacle origins"},
    {"keep_clear", T::kNumber, "m", "0", ">= 0",
     "from the start and goal to an obstacle's surface (at least safety_radius + collision "
     "radius)"},
    {"known", T::kBoolean, "", "true", "", "false leaves them out of the planner's prior map"},
};

constexpr KeySpec kReplanning[] = {
    {"enabled", T::kBoolean, "", "false", "",
     "re-plan on the online map (needs a range sensor; goto and inspect_line only)"},
    {"rate_hz", T::kNumber, "Hz", "5", "(0, sim.control_hz]",
     "how often the path ahead is checked"},
    {"horizon_s", T::kNumber, "s", "4", "(0, 10000]", "how much of the path ahead is checked"},
    {"planning_allowance_s", T::kNumber, "s", "0.2", "[0, 60]",
     "the hand-over comes this long after the check"},
    {"stop_late", T::kBoolean, "", "false", "",
     "stop a re-plan still searching at planning_allowance_s of wall clock (the run then "
     "depends on the machine's speed)"},
    {"blocked_timeout_s", T::kNumber, "s", "5", "(0, 10000000]",
     "hovering without a path this long fails the run as `blocked`"},
};

// ---- World files --------------------------------------------------------------------------

constexpr KeySpec kWorld[] = {
    {"name", T::kName, "", "", "", "", kRequired},
    {"geo", T::kMap, "", "", "",
     "where the world lies on Earth (uavsim import-osm; docs/osm.md); reports carry it"},
    {"bounds", T::kMap, "", "", "", "the flyable volume", kRequired},
    {"ground", T::kMap, "", "", "", "a collidable plane; leave it out for none"},
    {"objects", T::kList, "", "", "", "static obstacles"},
    {"power_lines", T::kList, "", "", "", "conductors: thin, sagging, the inspection target"},
    {"landing_pads", T::kList, "", "", "", ""},
};

constexpr KeySpec kGeo[] = {
    {"origin", T::kMap, "", "", "", "the WGS 84 point of the world's origin", kRequired},
    {"crs", T::kString, "", "", "", "the world frame's projection, a PROJ string"},
    {"source", T::kString, "", "", "", "where the data came from"},
    {"attribution", T::kString, "", "", "", "the data's attribution, carried into the reports"},
};

constexpr KeySpec kGeoOrigin[] = {
    {"lat", T::kNumber, "deg", "", "[-90, 90]", "latitude", kRequired},
    {"lon", T::kNumber, "deg", "", "[-180, 180]", "longitude", kRequired},
    {"alt_m", T::kNumber, "m", "0", "", "the height above the ellipsoid of z = 0"},
};

constexpr KeySpec kBounds[] = {
    {"min", T::kVec3, "m", "", "", "", kRequired},
    {"max", T::kVec3, "m", "", "", "above min on every axis", kRequired},
};

constexpr KeySpec kGround[] = {{"height", T::kNumber, "m", "0", "", ""}};

constexpr KeySpec kObject[] = {
    {"name", T::kName, "", "", "",
     "unique among objects, lines and pads; not `ground`; appears in reports", kRequired},
    {"class", T::kEnum, "", "generic", "tower | tree | building | hill | line | pad | generic",
     "colours and groups it in reports"},
    {"mesh", T::kPath, "", "", "", "a mesh file: OBJ, STL, PLY, DAE, glTF (docs/meshes.md)"},
    {"box", T::kMap, "", "", "", "centred on position"},
    {"sphere", T::kMap, "", "", "", ""},
    {"cylinder", T::kMap, "", "", "", "axis along its local z, centred on position"},
    {"voxels", T::kMap, "", "", "", "occupied cells from a voxel file"},
    {"scale", T::kNumberOrVec3, "", "1", "> 0",
     "a sphere takes a uniform scale, a cylinder the same along x and y"},
    {"position", T::kVec3, "m", "[0, 0, 0]", "", "where the shape's frame is", false, "", "voxels"},
    {"rpy_deg", T::kVec3, "deg", "[0, 0, 0]", "", "roll, pitch, yaw, applied z-y-x"},
    {"known", T::kBoolean, "", "true", "",
     "false leaves it out of the planner's prior map (a range sensor finds it)"},
    {"inspect", T::kBoolean, "", "by class", "",
     "an inspection target: by default towers, lines and every power line; once any object says "
     "true, exactly those that do (docs/inspection.md)"},
};

constexpr KeySpec kVoxels[] = {
    {"file", T::kPath, "", "", "", "a voxel file (below)", kRequired},
};

constexpr KeySpec kPowerLine[] = {
    {"name", T::kName, "", "", "", "unique among objects, lines and pads", kRequired},
    {"circuit", T::kString, "", "", "",
     "the line this span belongs to: its spans share it (inspect_line `circuit`)"},
    {"from", T::kVec3, "m", "", "", "attachment point", kRequired},
    {"to", T::kVec3, "m", "", "", "attachment point, not `from`", kRequired},
    {"sag", T::kNumber, "m", "0", ">= 0", "at mid-span (catenary); 0: straight"},
    {"radius", T::kNumber, "m", "0.015", "> 0", "of a conductor"},
    {"conductors", T::kInteger, "", "1", "[1, 64]", "parallel conductors ..."},
    {"spacing", T::kNumber, "m", "0", ">= 0",
     "... this far apart, horizontally across the span; more than their diameter"},
};

constexpr KeySpec kPad[] = {
    {"name", T::kName, "", "", "", "unique among objects, lines and pads", kRequired},
    {"position", T::kVec3, "m", "", "", "the centre of its top surface", kRequired},
    {"size", T::kPair, "m", "", "> 0", "[x, y]", kRequired},
};

constexpr KeySection kSections[] = {
    {"scenario", "Scenario file", kScenario},
    {"scenario.vehicle", "vehicle", kVehicle},
    {"scenario.vehicle.aero", "vehicle.aero", kVehicleAero},
    {"scenario.vehicle.battery", "vehicle.battery", kVehicleBattery},
    {"scenario.vehicle.payload", "vehicle.payload", kVehiclePayload},
    {"scenario.vehicle.payload.camera", "vehicle.payload.camera", kCamera},
    {"scenario.vehicle.payload.camera.gimbal", "vehicle.payload.camera.gimbal", kGimbal},
    {"scenario.mission", "mission", kMission},
    {"scenario.mission.waypoints[]", "mission.waypoints[]", kWaypoint},
    {"scenario.mission.initial", "mission.initial", kInitialState},
    {"scenario.planner", "planner", kPlanner},
    {"scenario.planner.astar", "planner.astar", kPlannerAstar},
    {"scenario.planner.apf_aco", "planner.apf_aco", kPlannerApfAco},
    {"scenario.planner.ompl", "planner.ompl", kPlannerOmpl},
    {"scenario.trajectory", "trajectory", kTrajectory},
    {"scenario.controller", "controller", kController},
    {"scenario.controller.avoidance", "controller.avoidance", kAvoidance},
    {"scenario.controller.position", "controller.position", kPositionLoop},
    {"scenario.controller.attitude", "controller.attitude", kAttitudeLoop},
    {"scenario.controller.rate", "controller.rate", kRateLoop},
    {"scenario.controller.mpc", "controller.mpc", kMpc},
    {"scenario.controller.indi", "controller.indi", kIndi},
    {"scenario.controller.feedforward", "controller.feedforward", kFeedforward},
    {"scenario.controller.disturbance_observer", "controller.disturbance_observer",
     kDisturbanceObserver},
    {"scenario.controller.final_descent", "controller.final_descent", kFinalDescentLoop},
    {"scenario.disturbances", "disturbances", kDisturbances},
    {"scenario.disturbances.wind", "disturbances.wind", kWind},
    {"scenario.disturbances.wind.turbulence", "disturbances.wind.turbulence", kTurbulence},
    {"scenario.disturbances.wind.gusts[]", "disturbances.wind.gusts[]", kGust},
    {"scenario.disturbances.sensors", "disturbances.sensors", kSensors},
    {"scenario.disturbances.sensors.gps", "disturbances.sensors.gps", kGps},
    {"scenario.disturbances.sensors.visual", "disturbances.sensors.visual", kVisual},
    {"scenario.disturbances.sensors.imu", "disturbances.sensors.imu", kImu},
    {"scenario.disturbances.sensors.obstacles", "disturbances.sensors.obstacles", kObstacleSensor},
    {"scenario.disturbances.sensors.range", "disturbances.sensors.range", kRange},
    {"scenario.disturbances.sensors.range.mount", "disturbances.sensors.range.mount", kMount},
    {"scenario.disturbances.dynamic_obstacles[]", "disturbances.dynamic_obstacles[]",
     kDynamicObstacle, "sphere | box"},
    {"scenario.disturbances.dynamic_obstacles[].sphere", "disturbances.dynamic_obstacles[].sphere",
     kSphere},
    {"scenario.disturbances.dynamic_obstacles[].box", "disturbances.dynamic_obstacles[].box", kBox},
    {"scenario.disturbances.dynamic_obstacles[].random_walk",
     "disturbances.dynamic_obstacles[].random_walk", kRandomWalk},
    {"scenario.disturbances.dynamic_obstacles[].random_walk.region",
     "disturbances.dynamic_obstacles[].random_walk.region", kRegion},
    {"scenario.sim", "sim", kSim},
    {"scenario.success", "success", kSuccess},
    {"scenario.monte_carlo", "monte_carlo", kMonteCarlo},
    {"scenario.monte_carlo.variations[]", "monte_carlo.variations[]", kVariation,
     "uniform | normal | choice"},
    {"scenario.monte_carlo.obstacles", "monte_carlo.obstacles", kRandomObstacles,
     "box | sphere | cylinder | mesh"},
    {"scenario.monte_carlo.obstacles.box", "monte_carlo.obstacles.box", kBox},
    {"scenario.monte_carlo.obstacles.sphere", "monte_carlo.obstacles.sphere", kSphere},
    {"scenario.monte_carlo.obstacles.cylinder", "monte_carlo.obstacles.cylinder", kCylinder},
    {"scenario.monte_carlo.obstacles.region", "monte_carlo.obstacles.region", kRegion},
    {"scenario.replanning", "replanning", kReplanning},
    {"scenario.inspection", "inspection", kInspection},
    {"world", "World file", kWorld},
    {"world.geo", "geo", kGeo},
    {"world.geo.origin", "geo.origin", kGeoOrigin},
    {"world.bounds", "bounds", kBounds},
    {"world.ground", "ground", kGround},
    {"world.objects[]", "objects[]", kObject, "mesh | box | sphere | cylinder | voxels"},
    {"world.objects[].box", "objects[].box", kBox},
    {"world.objects[].sphere", "objects[].sphere", kSphere},
    {"world.objects[].cylinder", "objects[].cylinder", kCylinder},
    {"world.objects[].voxels", "objects[].voxels", kVoxels},
    {"world.power_lines[]", "power_lines[]", kPowerLine},
    {"world.landing_pads[]", "landing_pads[]", kPad},
};

bool isIndex(std::string_view part) {
  return !part.empty() && part.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

std::span<const KeySection> keySections() { return kSections; }

const KeySection* findKeySection(std::string_view path) {
  // "world.objects.3.box" names the section "world.objects[].box".
  std::string normal;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    const std::string_view part = path.substr(start, dot - start);
    if (isIndex(part) && !normal.empty()) {
      normal += "[]";
    } else {
      normal += (normal.empty() ? "" : ".") + std::string(part);
    }
    start = dot + 1;
  }
  for (const KeySection& s : kSections) {
    if (s.path == normal) return &s;
  }
  return nullptr;
}

std::string_view keyTypeName(KeyType type) {
  switch (type) {
    case KeyType::kNumber:
      return "number";
    case KeyType::kInteger:
      return "integer";
    case KeyType::kSeed:
      return "seed";
    case KeyType::kBoolean:
      return "boolean";
    case KeyType::kString:
      return "string";
    case KeyType::kName:
      return "name";
    case KeyType::kPath:
      return "path";
    case KeyType::kEnum:
      return "enum";
    case KeyType::kVec3:
      return "vec3";
    case KeyType::kPair:
      return "pair";
    case KeyType::kPoints:
      return "points";
    case KeyType::kStrings:
      return "strings";
    case KeyType::kMap:
      return "map";
    case KeyType::kList:
      return "list";
    case KeyType::kNumberOrVec3:
      return "number_or_vec3";
    case KeyType::kNumberOrPair:
      return "number_or_pair";
    case KeyType::kEnumOrMap:
      return "enum_or_map";
    case KeyType::kNoneOrMap:
      return "none_or_map";
    case KeyType::kIntegerOrAll:
      return "integer_or_all";
    case KeyType::kIntegerOrUntilReserve:
      return "integer_or_until_reserve";
  }
  return "";
}

}  // namespace uavsim::sim
