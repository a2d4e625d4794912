#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "control/pid.h"
#include "sim/scenario/load_error.h"
#include "sim/scenario/scenario.h"
#include "tests/sim/temp_files.h"

namespace uavsim::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr const char* kWorld = R"(world:
  name: field
  bounds: {min: [0, 0, 0], max: [100, 100, 50]}
  ground: {height: 0.0}
)";

constexpr const char* kMinimal = R"(scenario:
  name: minimal
  world: world.yaml
  mission:
    type: goto
    start: [10, 10, 10]
    goal: [20, 10, 10]
)";

class ScenarioLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_.write("world.yaml", kWorld); }

  // The message of the LoadError that loading `yaml` as a scenario throws.
  std::string errorOf(const std::string& yaml, const std::vector<Override>& sets = {}) {
    const std::string file = dir_.write("scenario.yaml", yaml);
    try {
      loadScenario(file, sets);
    } catch (const LoadError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no LoadError for:\n" << yaml;
    return "";
  }

  std::string file(const std::string& name) const { return (dir_.path() / name).string(); }

  // kMinimal with `extra` appended inside the scenario map.
  static std::string minimalWith(const std::string& extra) { return kMinimal + extra; }

  uavsim::testing::TempDir dir_;
};

TEST_F(ScenarioLoaderTest, MinimalScenarioGetsDocumentedDefaults) {
  const Scenario s = loadScenario(dir_.write("s.yaml", kMinimal));
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.world.name, "field");
  EXPECT_EQ(s.sim.physics_hz, 1000);
  EXPECT_EQ(s.sim.control_hz, 500);
  EXPECT_EQ(s.sim.seed, 1u);
  EXPECT_EQ(s.vehicle.preset, "f450");
  EXPECT_DOUBLE_EQ(s.vehicle.mass_kg, 2.5);
  EXPECT_DOUBLE_EQ(4 * s.vehicle.max_rotor_thrust_N, 60.0);
  EXPECT_EQ(s.mission.goal_W, Eigen::Vector3d(20, 10, 10));
  EXPECT_DOUBLE_EQ(s.planner.apf_aco.rho, 0.4);
  EXPECT_EQ(s.planner.apf_aco.ants, 30);
}

// The planner keys fill planning's own option structs; what is not written keeps their defaults.
TEST_F(ScenarioLoaderTest, PlannerKeysFillThePlannersOptions) {
  const Scenario s = loadScenario(dir_.write(
      "s.yaml", minimalWith("  planner: {type: aco, astar: {connectivity: 18, heuristic: "
                            "euclidean}, apf_aco: {ants: 7, iterations: 9, stall_iterations: 4, "
                            "alpha: 1.5, beta: 2.5, gamma: 0.5, rho: 0.3, q: 50, omega: 2, "
                            "repulsion_radius: 2.5, field_heuristic: literal}}\n")));
  EXPECT_EQ(s.planner.type, PlannerType::kAco);
  EXPECT_EQ(s.planner.astar.connectivity, planning::Connectivity::k18);
  EXPECT_EQ(s.planner.astar.heuristic, planning::Heuristic::kEuclidean);
  const planning::AntColonyOptions& c = s.planner.apf_aco;
  EXPECT_EQ(c.ants, 7);
  EXPECT_EQ(c.iterations, 9);
  EXPECT_EQ(c.stall_iterations, 4);
  EXPECT_EQ(c.alpha, 1.5);
  EXPECT_EQ(c.beta, 2.5);
  EXPECT_EQ(c.gamma, 0.5);
  EXPECT_EQ(c.rho, 0.3);
  EXPECT_EQ(c.q, 50.0);
  EXPECT_EQ(c.omega, 2.0);
  EXPECT_EQ(c.field.repulsion_radius_m, 2.5);
  EXPECT_EQ(c.field.heuristic, planning::FieldHeuristic::kLiteral);
  const planning::AntColonyOptions defaults;
  EXPECT_EQ(c.elitist_weight, defaults.elitist_weight);
  EXPECT_EQ(c.max_steps, defaults.max_steps);
  EXPECT_EQ(c.field.epsilon, defaults.field.epsilon);
  const Scenario d = loadScenario(dir_.write("d.yaml", kMinimal));
  EXPECT_EQ(d.planner.astar.connectivity, planning::Connectivity::k26);
  EXPECT_EQ(d.planner.astar.heuristic, planning::Heuristic::kOctile);
  EXPECT_EQ(d.planner.apf_aco.field.heuristic, planning::FieldHeuristic::kIntent);
  EXPECT_EQ(d.planner.apf_aco.field.repulsion_radius_m, 1.5);
}

TEST_F(ScenarioLoaderTest, UnknownKeyIsLocatedAndSuggestsTheClosestKey) {
  const std::string msg = errorOf(minimalWith("  sim: {physcs_hz: 1000}\n"));
  EXPECT_THAT(msg, StartsWith(file("scenario.yaml") + ":8:9: error: "));
  EXPECT_THAT(msg, HasSubstr("unknown key 'physcs_hz'"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'physics_hz'?"));
}

TEST_F(ScenarioLoaderTest, WrongTypeNamesKeyAndExpectation) {
  const std::string msg = errorOf(minimalWith("  vehicle: {mass: heavy}\n"));
  EXPECT_THAT(msg, StartsWith(file("scenario.yaml") + ":8:19: error: scenario.vehicle.mass: "));
  EXPECT_THAT(msg, HasSubstr("expected a positive number, got 'heavy'"));
}

TEST_F(ScenarioLoaderTest, RangeSensorTakesItsTypesDefaultsAndChecksItsKeys) {
  const Scenario s = loadScenario(dir_.write(
      "scenario.yaml", minimalWith("  disturbances: {sensors: {range: {type: depth, sigma: 0.05, "
                                   "mount: {xyz: [0.1, 0, -0.05], rpy_deg: [0, 20, 0]}}}}\n")));
  ASSERT_TRUE(s.disturbances.sensors.range);
  const RangeSensorParams& r = *s.disturbances.sensors.range;
  EXPECT_EQ(r.type, RangeSensorType::kDepth);
  EXPECT_EQ(r.horizontal_beams, 64);
  EXPECT_EQ(r.max_range_m, 10.0);
  EXPECT_EQ(r.sigma_m, 0.05);
  EXPECT_EQ(r.mount_rpy_deg, Eigen::Vector3d(0, 20, 0));
  EXPECT_FALSE(loadScenario(dir_.write("scenario.yaml", kMinimal)).disturbances.sensors.range);
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {sigma: 0.1}}}\n")),
              HasSubstr("type"));
  // Issue 41 (18): a value out of its bounds is echoed as written, not rounded into them.
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, "
                                  "horizontal_fov_deg: 360.0000001}}}\n")),
              HasSubstr("expected an angle in (0, 360] deg, got 360.0000001"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: radar}}}\n")),
              HasSubstr("expected one of lidar, depth, got 'radar'"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, min_range: 5, "
                                  "max_range: 2}}}\n")),
              HasSubstr("scenario.disturbances.sensors.range.max_range: expected a finite number > "
                        "min_range (5), got 2"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, "
                                  "horizontal_beams: 2000, vertical_beams: 1000}}}\n")),
              HasSubstr("at most 1000000"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: depth, "
                                  "horizontal_fov_deg: 180}}}\n")),
              HasSubstr("an angle in (0, 180) deg"));
  // The names without the unit suffix are refused, naming the new ones.
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, "
                                  "horizontal_fov: 90}}}\n")),
              AllOf(HasSubstr("disturbances.sensors.range.horizontal_fov"),
                    HasSubstr("renamed horizontal_fov_deg")));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, "
                                  "vertical_fov: 20}}}\n")),
              HasSubstr("renamed vertical_fov_deg"));
  const Scenario fov = loadScenario(dir_.write(
      "fov.yaml", std::string(kMinimal) + "  disturbances: {sensors: {range: {type: lidar, "
                                          "horizontal_fov_deg: 90, vertical_fov_deg: 20}}}\n"));
  ASSERT_TRUE(fov.disturbances.sensors.range);
  EXPECT_EQ(fov.disturbances.sensors.range->horizontal_fov_deg, 90.0);
  EXPECT_EQ(fov.disturbances.sensors.range->vertical_fov_deg, 20.0);
  EXPECT_THAT(errorOf(minimalWith("  sim: {save_map: true}\n")),
              HasSubstr("save_map: the map is built from a range sensor"));
}

TEST_F(ScenarioLoaderTest, RangeSensorPresetsGiveTheRealDensitiesAndKeysStillOverrideThem) {
  const auto range = [&](const std::string& block) {
    return *loadScenario(
                dir_.write("scenario.yaml", minimalWith("  sim: {max_time: 60}\n"
                                                        "  disturbances: {sensors: {range: " +
                                                        block + "}}\n")))
                .disturbances.sensors.range;
  };
  const RangeSensorParams vlp16 = range("{type: lidar, preset: vlp16}");
  EXPECT_EQ(vlp16.horizontal_beams, 1800);  // 0.2 deg
  EXPECT_EQ(vlp16.vertical_beams, 16);
  EXPECT_EQ(vlp16.rate_hz, 10.0);
  EXPECT_EQ(vlp16.max_range_m, 100.0);
  EXPECT_TRUE(vlp16.discretize);
  EXPECT_FALSE(range("{type: lidar}").discretize);
  EXPECT_FALSE(range("{type: lidar, preset: vlp16, discretize: false}").discretize);
  const RangeSensorParams d435 = range("{type: depth, preset: d435, max_range: 6}");
  EXPECT_EQ(d435.horizontal_beams, 640);
  EXPECT_EQ(d435.vertical_beams, 480);
  EXPECT_EQ(d435.rate_hz, 30.0);
  EXPECT_EQ(d435.max_range_m, 6.0);
  EXPECT_NEAR(d435.beam_divergence_rad, 87.0 * std::numbers::pi / 180.0 / 640.0, 1e-15);
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: depth, "
                                  "preset: vlp16}}}\n")),
              AllOf(StartsWith(file("scenario.yaml") + ":8:"),
                    HasSubstr("preset 'vlp16' is a lidar, but type is depth")));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {range: {type: lidar, "
                                  "preset: hdl64}}}\n")),
              HasSubstr("expected one of vlp16, d435, got 'hdl64'"));
}

TEST_F(ScenarioLoaderTest, QuotedNumberIsAString) {
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {mass: \"2.5\"}\n")),
              HasSubstr("expected a positive number"));
}

TEST_F(ScenarioLoaderTest, WrongVectorLength) {
  const std::string msg = errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: goto, start: [1, 2], goal: [3, 4, 5]}
)");
  EXPECT_THAT(msg, HasSubstr(":4:32: error: scenario.mission.start: expected a sequence of 3 "
                             "numbers, got a sequence of 2"));
}

TEST_F(ScenarioLoaderTest, NanAndInfinityAreRejected) {
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {mass: .nan}\n")),
              HasSubstr("scenario.vehicle.mass: expected a positive number, got '.nan'"));
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {kf: .inf}\n")),
              HasSubstr("scenario.vehicle.kf: expected a positive number, got '.inf'"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {wind: {mean: [1, -.inf, 0]}}\n")),
              HasSubstr("scenario.disturbances.wind.mean.1: expected a finite number"));
}

TEST_F(ScenarioLoaderTest, ZeroOrNegativeWherePositiveIsNeeded) {
  EXPECT_THAT(errorOf(minimalWith("  trajectory: {max_speed: 0}\n")),
              HasSubstr("scenario.trajectory.max_speed: expected a positive number, got 0"));
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {mass: -1}\n")),
              HasSubstr("scenario.vehicle.mass: expected a positive number, got -1"));
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: -5}\n")),
              HasSubstr("scenario.sim.physics_hz: expected an integer in [1, 1000000]"));
  EXPECT_THAT(errorOf(minimalWith("  planner: {safety_radius: -0.1}\n")),
              HasSubstr("scenario.planner.safety_radius: expected a number >= 0"));
}

TEST_F(ScenarioLoaderTest, IntegerKeysRejectFractions) {
  EXPECT_THAT(errorOf(minimalWith("  planner: {apf_aco: {ants: 2.5}}\n")),
              HasSubstr("scenario.planner.apf_aco.ants: expected an integer"));
}

TEST_F(ScenarioLoaderTest, IntegerKeysTakeAWholeNumberInAnySpelling) {
  const auto physicsHz = [&](const std::string& text) {
    return loadScenario(dir_.write("s.yaml", minimalWith("  sim: {physics_hz: " + text + "}\n")))
        .sim.physics_hz;
  };
  EXPECT_EQ(physicsHz("1e6"), 1000000);
  EXPECT_EQ(physicsHz("2000.0"), 2000);
  EXPECT_EQ(physicsHz("1.5e3"), 1500);
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: 1e7}\n")),
              HasSubstr("scenario.sim.physics_hz: expected an integer in [1, 1000000], got '1e7'"));
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: 1e300}\n")),
              HasSubstr("expected an integer in [1, 1000000], got '1e300'"));
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: 400.5}\n")),
              HasSubstr("expected an integer in [1, 1000000], got '400.5'"));
}

TEST_F(ScenarioLoaderTest, MissingWorldFileIsLocatedAtTheWorldKey) {
  const std::string msg = errorOf(R"(scenario:
  name: x
  world: nowhere.yaml
  mission: {type: goto, start: [1, 2, 3], goal: [3, 4, 5]}
)");
  EXPECT_THAT(msg, HasSubstr(":3:10: error: scenario.world: world file '"));
  EXPECT_THAT(msg, HasSubstr("nowhere.yaml' not found"));
}

TEST_F(ScenarioLoaderTest, MissingRequiredKeys) {
  EXPECT_THAT(errorOf("scenario:\n  name: x\n  world: world.yaml\n"),
              HasSubstr("missing required key 'mission'"));
  EXPECT_THAT(errorOf("scenario:\n  world: world.yaml\n"),
              HasSubstr("missing required key 'name'"));
  EXPECT_THAT(errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: goto, start: [1, 2, 3]}
)"),
              HasSubstr("missing required key 'goal'"));
}

TEST_F(ScenarioLoaderTest, UnknownEnumValueListsTheChoices) {
  EXPECT_THAT(errorOf(minimalWith("  planner: {type: rrt}\n")),
              HasSubstr("scenario.planner.type: expected one of astar, apf_aco, straight, apf, "
                        "aco, rrt_star, informed_rrt_star, bit_star, prm_star, rrt_connect, got "
                        "'rrt'"));
}

TEST_F(ScenarioLoaderTest, StartOutsideBoundsNamesTheBound) {
  const std::string msg = errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: goto, start: [10, 10, 60], goal: [3, 4, 5]}
)");
  EXPECT_THAT(msg, HasSubstr("scenario.mission.start: [10, 10, 60] is outside the world bounds: "
                             "z = 60 is above bounds.max z = 50"));
}

TEST_F(ScenarioLoaderTest, GoalTouchingTheGroundIsRejected) {
  EXPECT_THAT(errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: goto, start: [10, 10, 5], goal: [3, 4, 0.1]}
)"),
              HasSubstr("scenario.mission.goal: [3, 4, 0.1] is 0.1 m above the ground"));
}

TEST_F(ScenarioLoaderTest, DuplicateKey) {
  EXPECT_THAT(errorOf(minimalWith("  sim: {seed: 1, seed: 2}\n")),
              HasSubstr("duplicate key 'seed'"));
}

TEST_F(ScenarioLoaderTest, MalformedYamlIsLocated) {
  const std::string msg = errorOf("scenario:\n  name: [unclosed\n");
  EXPECT_THAT(msg, StartsWith(file("scenario.yaml") + ":"));
  EXPECT_THAT(msg, HasSubstr("invalid YAML"));
}

TEST_F(ScenarioLoaderTest, EmptyFileAndWrongTopLevel) {
  // FILE:LINE:COL even with no node to point at: the file's start.
  EXPECT_EQ(errorOf(""), file("scenario.yaml") +
                             ":1:1: error: the file is empty; expected a map with the top-level "
                             "key 'scenario:'");
  EXPECT_THAT(errorOf("# nothing but a comment\n"), HasSubstr(":1:1: error: the file is empty"));
  EXPECT_THAT(errorOf("- 1\n- 2\n"), HasSubstr("top-level key 'scenario:'"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "extra: 1\n"), HasSubstr("unknown top-level key"));
}

TEST_F(ScenarioLoaderTest, ControlRateMustDividePhysicsRate) {
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: 1000, control_hz: 300}\n")),
              HasSubstr("scenario.sim.control_hz: must divide physics_hz (1000)"));
  // With the default control_hz, located at what was written (it had no line).
  EXPECT_THAT(errorOf(minimalWith("  sim: {physics_hz: 1}\n")),
              HasSubstr("scenario.yaml:8:21: error: scenario.sim.physics_hz: is not a multiple of "
                        "the default control_hz (500)"));
}

TEST_F(ScenarioLoaderTest, VehicleThatCannotHoverIsRejected) {
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {mass: 7}\n")),
              HasSubstr("the vehicle cannot hover"));
}

TEST_F(ScenarioLoaderTest, MotorTauTakesOneOrTwoTimeConstants) {
  Scenario s = loadScenario(dir_.write("a.yaml", minimalWith("  vehicle: {motor_tau: 0.02}\n")));
  EXPECT_DOUBLE_EQ(s.vehicle.motor_tau_up_s, 0.02);
  EXPECT_DOUBLE_EQ(s.vehicle.motor_tau_down_s, 0.02);
  s = loadScenario(dir_.write("b.yaml", minimalWith("  vehicle: {motor_tau: [0.02, 0.04]}\n")));
  EXPECT_DOUBLE_EQ(s.vehicle.motor_tau_up_s, 0.02);
  EXPECT_DOUBLE_EQ(s.vehicle.motor_tau_down_s, 0.04);
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {motor_tau: [0.02, 0.04, 1]}\n")),
              HasSubstr("expected a sequence of 2 numbers"));
}

TEST_F(ScenarioLoaderTest, KeysOfAnotherMissionTypeAreRejected) {
  EXPECT_THAT(errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: goto, start: [1, 2, 3], goal: [3, 4, 5], pad: pad_a}
)"),
              HasSubstr("scenario.mission.pad: only read for mission type land"));
}

TEST_F(ScenarioLoaderTest, LandOnAPadTheWorldDoesNotHave) {
  EXPECT_THAT(errorOf(R"(scenario:
  name: x
  world: world.yaml
  mission: {type: land, start: [1, 2, 3], pad: pad_a}
)"),
              HasSubstr("has no landing pad named 'pad_a'"));
}

// The cascade preset's attitude loop has no integral (integral_limit 0): a file may say so too.
// The loop's gains are checked once, by control::validate(), whose refusal the loader relocates to
// the element of the key that set it (file, line and column), with --set values likewise.
TEST_F(ScenarioLoaderTest, LoopGainsAreTheControllersToCheckAndTheLoaderLocatesItsRefusal) {
  const Scenario s = loadScenario(
      dir_.write("s.yaml", minimalWith("  controller: {attitude: {integral_limit: [0, 0, 0]}, "
                                       "rate: {output_limit: [0, 0, 10]}}\n")));
  EXPECT_EQ(s.controller.gains.attitude.integral_limit, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.controller.gains.rate.output_limit, Eigen::Vector3d(0, 0, 10));
  const std::string path = file("scenario.yaml");
  EXPECT_THAT(
      errorOf(minimalWith("  controller:\n    attitude:\n      integral_limit: [0, -1, 0]\n")),
      StartsWith(path + ":10:27: error: scenario.controller.attitude.integral_limit.1: "
                        "expected a finite number >= 0, got -1"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {final_descent: {kd: [1, 2, -0.5]}}\n")),
              HasSubstr("scenario.controller.final_descent.kd.2: expected a finite number >= 0, "
                        "got -0.5"));
  EXPECT_THAT(errorOf(kMinimal, {{"controller.rate.derivative_cutoff_hz", "0"}}),
              HasSubstr("scenario.controller.rate.derivative_cutoff_hz: expected a number > 0 Hz, "
                        "got 0"));
}

// Each controller value is checked once, by its library, and the loader relocates the refusal.
TEST_F(ScenarioLoaderTest, ControllerValuesTakeWhatTheirLibrariesTake) {
  const std::string path = file("scenario.yaml");
  // A derivative cut-off of .inf is the PID's unfiltered backward difference.
  const Scenario s = loadScenario(
      dir_.write("s.yaml", minimalWith("  controller: {rate: {derivative_cutoff_hz: .inf}}\n")));
  EXPECT_TRUE(std::isinf(s.controller.gains.rate.derivative_cutoff_hz));
  EXPECT_NO_THROW(control::Pid(control::axisGains(s.controller.gains.rate, 0)));
  EXPECT_THAT(errorOf(minimalWith("  controller: {rate: {derivative_cutoff_hz: .nan}}\n")),
              HasSubstr("scenario.controller.rate.derivative_cutoff_hz: expected a positive number "
                        "or .inf, got '.nan'"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {rate: {derivative_cutoff_hz: -.inf}}\n")),
              HasSubstr("got '-.inf'"));
  // The tilt limit: any angle short of horizontal, in degrees in the file.
  const Scenario steep =
      loadScenario(dir_.write("steep.yaml", minimalWith("  controller: {max_tilt_deg: 85}\n")));
  EXPECT_DOUBLE_EQ(steep.controller.gains.max_tilt_rad, 85.0 * std::numbers::pi / 180.0);
  EXPECT_THAT(errorOf(minimalWith("  controller:\n    max_tilt_deg: 90\n")),
              StartsWith(path + ":9:19: error: scenario.controller.max_tilt_deg: expected an angle "
                                "in (0, 90) degrees"));
  // The reactive layer's safety radius: 0 dodges contact only.
  const Scenario bare = loadScenario(
      dir_.write("bare.yaml", minimalWith("  controller: {avoidance: {safety_radius: 0}}\n")));
  EXPECT_EQ(bare.controller.avoidance.safety_radius_m, 0.0);
  EXPECT_THAT(errorOf(minimalWith("  controller:\n    avoidance:\n      safety_radius: -1\n")),
              StartsWith(path + ":10:22: error: scenario.controller.avoidance.safety_radius: "
                                "expected a finite number >= 0, got -1"));
  // Its horizon and largest offset: > 0, as the layer takes them (0 would never dodge).
  EXPECT_THAT(errorOf(minimalWith("  controller:\n    avoidance:\n      horizon: 0\n")),
              StartsWith(path + ":10:16: error: scenario.controller.avoidance.horizon: "
                                "expected a finite number > 0, got 0"));
  EXPECT_THAT(errorOf(minimalWith("  controller:\n    avoidance:\n      max_offset: 0\n")),
              StartsWith(path + ":10:19: error: scenario.controller.avoidance.max_offset: "
                                "expected a finite number > 0, got 0"));
}

// The values each library checks itself: the loader relocates the refusal to the key that set
// the value (line 8 is the first after kMinimal).
TEST_F(ScenarioLoaderTest, ALibrarysRefusalIsLocatedAtTheKey) {
  const std::string path = file("scenario.yaml");
  const struct {
    const char* yaml;
    const char* error;  // after "PATH:"
  } cases[] = {
      {"  controller:\n    preset: indi\n    indi:\n      filter_cutoff_hz: 0\n",
       "11:25: error: scenario.controller.indi.filter_cutoff_hz: expected a finite number > 0, "
       "got 0"},
      {"  controller:\n    preset: mpc\n    mpc:\n      step: 0\n",
       "11:13: error: scenario.controller.mpc.step: expected a finite number > 0, got 0"},
      {"  controller:\n    preset: mpc\n    mpc:\n      solve_hz: 20000\n",
       "11:17: error: scenario.controller.mpc.solve_hz: expected a rate in (0, 10000] Hz "
       "(solve_period_s a finite number >= 0.0001), got 20000"},
      {"  controller:\n    disturbance_observer:\n      wind_time_constant: 0\n",
       "10:27: error: scenario.controller.disturbance_observer.wind_time_constant: expected a "
       "finite number > 0, got 0"},
      {"  disturbances:\n    sensors:\n      obstacles:\n        range: 0\n",
       "11:16: error: scenario.disturbances.sensors.obstacles.range: expected a finite number > "
       "0, got 0"},
      {"  disturbances:\n    sensors:\n      gps:\n        latency: 1.5\n",
       "11:18: error: scenario.disturbances.sensors.gps.latency: expected a number in [0, 1], "
       "got 1.5"},
      {"  disturbances:\n    sensors:\n      preset: visual\n      visual:\n"
       "        dropout_mean_frames: 0.5\n",
       "12:30: error: scenario.disturbances.sensors.visual.dropout_mean_frames: expected a finite "
       "number >= 1, got 0.5"},
      {"  disturbances:\n    sensors:\n      range:\n        type: lidar\n        dropout: 1\n",
       "12:18: error: scenario.disturbances.sensors.range.dropout: expected a number in [0, 1), "
       "got 1"},
      {"  disturbances:\n    sensors:\n      range:\n        type: lidar\n"
       "        beam_divergence: 0.6\n",
       "12:26: error: scenario.disturbances.sensors.range.beam_divergence: expected a number in "
       "[0, 0.5], got 0.6"},
      {"  disturbances:\n    sensors:\n      range:\n        type: depth\n"
       "        min_return_fraction: 1.5\n",
       "12:30: error: scenario.disturbances.sensors.range.min_return_fraction: expected a number "
       "in (0, 1], got 1.5"},
      {"  disturbances:\n    sensors:\n      range:\n        type: lidar\n"
       "        max_range: 0.2\n",
       "12:20: error: scenario.disturbances.sensors.range.max_range: expected a finite number > "
       "min_range (0.3), got 0.2"},
      {"  disturbances:\n    sensors:\n      range:\n        type: depth\n"
       "        min_range: 12\n",
       "12:20: error: scenario.disturbances.sensors.range.min_range: expected a number below "
       "max_range (10 m, the default), got 12"},
      {"  planner:\n    apf_aco:\n      ants: 0\n",
       "10:13: error: scenario.planner.apf_aco.ants: expected a number in [1, 100000], got 0"},
      // Past an int, or no integer: the reader's refusal, in the library's range.
      {"  planner:\n    apf_aco:\n      ants: 5000000000\n",
       "10:13: error: scenario.planner.apf_aco.ants: expected an integer in [1, 100000], got "
       "'5000000000'"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(errorOf(minimalWith(c.yaml)), path + ":" + c.error) << c.yaml;
  }
  // The ranges their meanings give, wider than the loader's own copies took: a cut-off above
  // 0.45 of the sample rate is taken as that, any step and time constant is a model's.
  const Scenario wide = loadScenario(dir_.write(
      "wide.yaml",
      minimalWith("  controller:\n    preset: mpc\n    estimator: ekf\n    mpc: {step: 2}\n"
                  "    disturbance_observer: {force_time_constant: 500, wind_time_constant: 5000}\n"
                  "  disturbances:\n    sensors:\n      preset: visual\n"
                  "      visual: {dropout_mean_frames: 1e7}\n")));
  EXPECT_EQ(wide.controller.mpc.step_s, 2.0);
  EXPECT_EQ(wide.controller.gains.terms.observer.wind_time_constant_s, 5000.0);
  EXPECT_EQ(wide.disturbances.sensors.gps.dropout_mean_fixes, 1e7);
  const Scenario fast = loadScenario(dir_.write(
      "fast.yaml", minimalWith("  controller: {preset: indi, indi: {filter_cutoff_hz: 5000}}\n")));
  EXPECT_EQ(fast.controller.indi.filter_cutoff_hz, 5000.0);
}

TEST_F(ScenarioLoaderTest, NestedSectionsAreValidatedToo) {
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {wind: {gusts: [{start: 1, duration: 0, "
                                  "amplitude: [1, 0, 0]}]}}\n")),
              HasSubstr("scenario.disturbances.wind.gusts.0.duration: expected a positive number"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {position: {kp: [1, 1]}}\n")),
              HasSubstr("scenario.controller.position.kp: expected a sequence of 3 numbers"));
  EXPECT_THAT(
      errorOf(minimalWith("  monte_carlo: {runs: 10, variations: [{path: vehicle.mass}]}\n")),
      HasSubstr("expected exactly one of 'uniform: [lo, hi]'"));
  EXPECT_THAT(errorOf(minimalWith("  planner: {apf_aco: {rho: 1.5}}\n")),
              HasSubstr("scenario.planner.apf_aco.rho: expected a number in (0, 1], got 1.5"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {dynamic_obstacles: [{name: b, sphere: "
                                  "{radius: 0.2}, box: {size: [1, 1, 1]}, waypoints: [[1, 1, "
                                  "1]]}]}\n")),
              HasSubstr("expected exactly one shape"));
}

TEST_F(ScenarioLoaderTest, SensingAvoidanceAndLandingKeysAreRead) {
  const Scenario s = loadScenario(dir_.write("s.yaml", minimalWith(R"(  vehicle: {rotor_radius: 0.1}
  controller:
    estimator: ekf
    reactive: false
    avoidance: {safety_radius: 3, horizon: 1.5, max_offset: 5, max_speed: 2, max_accel: 3}
  disturbances:
    sensors:
      gps: {sigma: 0.2, rate_hz: 5, latency: 0.1, bias_walk: 0.01}
      imu: {rate_hz: 250, gyro_noise: 0.002, accel_noise: 0.04, gyro_bias_walk: 1e-4,
            accel_bias_walk: 1e-3}
      obstacles: {range: 20, sigma: 0.1, rate_hz: 10}
    dynamic_obstacles:
      - {name: hawk, sphere: {radius: 0.4}, waypoints: [[5, 5, 5]], speed: 4, start: 2,
         random_walk: {region: {min: [1, 1, 1], max: [30, 30, 20]}}}
      - {name: truck, box: {size: [4, 2, 2]}, waypoints: [[1, 1, 1], [9, 1, 1]], loop: true}
)")));
  EXPECT_DOUBLE_EQ(s.vehicle.rotor_radius_m, 0.1);
  EXPECT_EQ(s.controller.estimator, Estimator::kEkf);
  EXPECT_FALSE(s.controller.reactive);
  EXPECT_DOUBLE_EQ(s.controller.avoidance.safety_radius_m, 3.0);
  EXPECT_DOUBLE_EQ(s.controller.avoidance.horizon_s, 1.5);
  EXPECT_DOUBLE_EQ(s.controller.avoidance.max_accel_mps2, 3.0);
  const SensorParams& sn = s.disturbances.sensors;
  EXPECT_DOUBLE_EQ(sn.gps.latency_s, 0.1);
  EXPECT_DOUBLE_EQ(sn.imu.rate_hz, 250.0);
  EXPECT_DOUBLE_EQ(sn.imu.accel_bias_walk, 1e-3);
  EXPECT_DOUBLE_EQ(sn.obstacles.range_m, 20.0);
  EXPECT_DOUBLE_EQ(sn.obstacles.rate_hz, 10.0);
  ASSERT_EQ(s.disturbances.dynamic_obstacles.size(), 2u);
  const DynamicObstacle& hawk = s.disturbances.dynamic_obstacles[0];
  EXPECT_EQ(hawk.motion, DynamicObstacle::Motion::kRandomWalk);
  EXPECT_EQ(hawk.walk_region.max_W, Eigen::Vector3d(30, 30, 20));
  EXPECT_DOUBLE_EQ(hawk.start_s, 2.0);
  const DynamicObstacle& truck = s.disturbances.dynamic_obstacles[1];
  EXPECT_EQ(truck.shape, DynamicObstacleShape::kBox);
  EXPECT_EQ(truck.motion, DynamicObstacle::Motion::kWaypoints);
  EXPECT_TRUE(truck.loop);
}

TEST_F(ScenarioLoaderTest, SensingAvoidanceAndLandingKeysAreValidated) {
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {gps: {rate_hz: 2000}}}\n")),
              HasSubstr("scenario.disturbances.sensors.gps.rate_hz: expected a rate in (0, "
                        "sim.physics_hz = 1000] Hz, got 2000"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {imu: {gyro_noise: -1}}}\n")),
              HasSubstr("scenario.disturbances.sensors.imu.gyro_noise: expected a number >= 0"));
  EXPECT_THAT(
      errorOf(minimalWith("  disturbances: {sensors: {obstacles: {range: 0}}}\n")),
      HasSubstr("scenario.disturbances.sensors.obstacles.range: expected a finite number > 0"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {avoidance: {horizon: -1}}\n")),
              HasSubstr("scenario.controller.avoidance.horizon: expected a finite number > 0"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {avoidance: {safety: 1}}\n")),
              HasSubstr("unknown key 'safety'; expected one of: safety_radius, horizon"));
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {rotor_radius: -0.1}\n")),
              HasSubstr("scenario.vehicle.rotor_radius: expected a number >= 0"));
  // A random walk: one starting point, no loop, a region inside the world.
  const std::string walk = "  disturbances: {dynamic_obstacles: [{name: b, sphere: {radius: 0.2}, ";
  EXPECT_THAT(errorOf(minimalWith(walk + "waypoints: [[1, 1, 1], [2, 2, 2]], random_walk: "
                                         "{region: {min: [0, 0, 0], max: [5, 5, 5]}}}]}\n")),
              HasSubstr("a random walk takes exactly one waypoint, its starting point; got 2"));
  EXPECT_THAT(errorOf(minimalWith(walk + "waypoints: [[1, 1, 1]], loop: true, random_walk: "
                                         "{region: {min: [0, 0, 0], max: [5, 5, 5]}}}]}\n")),
              HasSubstr("dynamic_obstacles.0.loop: only read for waypoint paths"));
  EXPECT_THAT(errorOf(minimalWith(walk + "waypoints: [[1, 1, 1]], random_walk: "
                                         "{region: {min: [0, 0, 0], max: [500, 5, 5]}}}]}\n")),
              HasSubstr("the region must lie inside the world bounds"));
  EXPECT_THAT(errorOf(minimalWith(walk + "waypoints: [[1, 1, 1]], random_walk: "
                                         "{region: {min: [3, 0, 0], max: [1, 5, 5]}}}]}\n")),
              HasSubstr("expected max >= min on every axis"));
  EXPECT_THAT(errorOf(minimalWith(walk + "waypoints: [[1, 1, 1]], random_walk: {}}]}\n")),
              HasSubstr("missing required key 'region'"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {dynamic_obstacles: [{name: ground, sphere: "
                                  "{radius: 0.2}, waypoints: [[1, 1, 1]]}]}\n")),
              HasSubstr("'ground' already names something in world 'field'"));
}

TEST_F(ScenarioLoaderTest, PlannerGridIsBoundedByWhatKeepsEveryCell) {
  // 100 x 100 x 50 m at 0.2 m is 6.25e7 cells: A* costs what it touches, up to 2^27 cells; the
  // planners and stages that keep an array over every cell stop at 2^25, jump point search at
  // 2^31 - 1.
  EXPECT_NO_THROW(loadScenario(
      dir_.write("a.yaml", minimalWith("  planner: {type: astar, resolution: 0.2}\n"))));
  const std::string colony = errorOf(minimalWith("  planner: {type: aco, resolution: 0.2}\n"));
  EXPECT_THAT(colony, HasSubstr("planner.resolution"));
  EXPECT_THAT(colony, HasSubstr("this planner keeps every cell); at most 2^25"));
  EXPECT_THAT(errorOf(minimalWith("  planner: {type: astar, resolution: 0.2}\n"
                                  "  disturbances: {sensors: {range: {type: lidar}}}\n"
                                  "  replanning: {enabled: true}\n")),
              HasSubstr("the online map of a range sensor keeps every cell"));
  EXPECT_THAT(errorOf(minimalWith("  planner: {type: astar, search: astar, resolution: 0.1}\n")),
              HasSubstr("needs a grid of 5.0e8 cells (about 11 GB of address space"));
  // Jump point search (the default) reads a grid computed where it goes: bounded by its 32-bit
  // cell indices only.
  EXPECT_NO_THROW(loadScenario(
      dir_.write("b.yaml", minimalWith("  planner: {type: astar, resolution: 0.1}\n"))));
  EXPECT_THAT(errorOf(minimalWith("  planner: {type: astar, resolution: 0.05}\n")),
              HasSubstr("needs a grid of 4.0e9 cells; at most 2^31 - 1"));
}

// What a flight keeps and steps grows with max_time: estimated before it is flown.
TEST_F(ScenarioLoaderTest, FlightLengthIsBoundedByTheRowsItKeepsAndTheStepsItTakes) {
  // 2.9 h at 100 Hz is 1.04e6 rows, within 2^20; 3 h is not.
  EXPECT_NO_THROW(loadScenario(dir_.write("a.yaml", minimalWith("  sim: {max_time: 10400}\n"))));
  EXPECT_THAT(errorOf(minimalWith("  sim: {max_time: 10800}\n")),
              AllOf(HasSubstr("scenario.sim.max_time: max_time x log_hz is 1.1e6 logged rows"),
                    HasSubstr("above the limit of 1.0e6 rows")));
  EXPECT_THAT(errorOf(minimalWith("  sim: {max_time: 20, physics_hz: 1000000, log_hz: 1000000}\n")),
              HasSubstr("scenario.sim.log_hz: max_time x log_hz is 2.0e7 logged rows"));
  // A detail log keeps a row per physics step.
  EXPECT_THAT(errorOf(minimalWith("  sim: {max_time: 1100, detail_log: true}\n")),
              HasSubstr("scenario.sim.detail_log: max_time x (log_hz + physics_hz, detail_log)"));
  // The log thinned to 1 Hz still leaves the steps: 1e10 at 1 kHz.
  EXPECT_THAT(errorOf(minimalWith("  sim: {max_time: 1e7, log_hz: 1}\n")),
              HasSubstr("max_time x physics_hz is 1.0e10 physics steps, above the limit of 1.1e9"));
  // A sampling planner's time limit bounds its plan (its iterations may be unbounded).
  EXPECT_THAT(errorOf(minimalWith("  planner: {type: rrt_star, ompl: {time_limit: 1e12}}\n")),
              HasSubstr("scenario.planner.ompl.time_limit: expected a time in (0, 3600] s"));
}

TEST_F(ScenarioLoaderTest, SetOverridesScalarsByDottedPath) {
  const std::string f =
      dir_.write("s.yaml", minimalWith("  disturbances: {wind: {mean: [1, 2, 3]}}\n"));
  const Scenario s = loadScenario(f, {{"sim.seed", "7"},
                                      {"disturbances.wind.mean.0", "4"},
                                      {"planner.type", "astar"},
                                      {"scenario.controller.reactive", "false"},
                                      {"trajectory.max_speed", "5.5"}});
  EXPECT_EQ(s.sim.seed, 7u);
  EXPECT_EQ(s.disturbances.wind.mean_mps, Eigen::Vector3d(4, 2, 3));
  EXPECT_EQ(s.planner.type, PlannerType::kAstar);
  EXPECT_FALSE(s.controller.reactive);
  EXPECT_DOUBLE_EQ(s.trajectory.max_speed_mps, 5.5);
}

// The contract's own example, on a file without the block: the element replaces the default's.
TEST_F(ScenarioLoaderTest, SetReachesAnElementOfASequenceTheFileLeavesOut) {
  const std::string f = dir_.write("s.yaml", kMinimal);
  const Scenario s = loadScenario(f, {{"disturbances.wind.mean.0", "4"},
                                      {"disturbances.wind.mean.2", "-1"},
                                      {"vehicle.inertia.1", "0.03"}});
  EXPECT_EQ(s.disturbances.wind.mean_mps, Eigen::Vector3d(4, 0, -1));
  const Scenario defaults = loadScenario(f);
  EXPECT_EQ(s.vehicle.inertia_diag_kgm2,
            Eigen::Vector3d(defaults.vehicle.inertia_diag_kgm2.x(), 0.03,
                            defaults.vehicle.inertia_diag_kgm2.z()));
  // Validated like a written element, and named by the --set that wrote it.
  EXPECT_THAT(errorOf(kMinimal, {{"vehicle.inertia.1", "-2"}}),
              AllOf(StartsWith("--set vehicle.inertia.1=-2: error: scenario.vehicle.inertia.1: "
                               "expected a positive number")));
  EXPECT_THAT(errorOf(kMinimal, {{"disturbances.wind.mean.3", "1"}}),
              AllOf(StartsWith("--set disturbances.wind.mean.3=1: error: "),
                    HasSubstr("has 3 elements; '3' is not an index into it")));
}

// Pairs too (the camera's resolution and pitch limits, the motor's two time constants); and a
// pair without a default has no element to replace, which the error says.
TEST_F(ScenarioLoaderTest, SetReachesAnElementOfAPairTheFileLeavesOut) {
  const std::string f = dir_.write("s.yaml", kMinimal);
  const Scenario defaults = loadScenario(f);
  const Scenario s = loadScenario(f, {{"vehicle.payload.camera.resolution.1", "1080"},
                                      {"vehicle.payload.camera.gimbal.pitch_limits_deg.0", "-60"},
                                      {"vehicle.motor_tau.1", "0.05"}});
  ASSERT_TRUE(s.camera.has_value());
  EXPECT_EQ(s.camera->width_px, CameraParams{}.width_px);
  EXPECT_EQ(s.camera->height_px, 1080);
  EXPECT_EQ(s.camera->gimbal.pitch_limits_deg,
            Eigen::Vector2d(-60, CameraParams{}.gimbal.pitch_limits_deg[1]));
  EXPECT_EQ(s.vehicle.motor_tau_up_s, defaults.vehicle.motor_tau_up_s);
  EXPECT_EQ(s.vehicle.motor_tau_down_s, 0.05);
  EXPECT_THAT(errorOf(kMinimal, {{"vehicle.payload.camera.resolution.0", "10.5"}}),
              StartsWith("--set vehicle.payload.camera.resolution.0=10.5: error: "
                         "scenario.vehicle.payload.camera.resolution.0: expected an integer"));
  EXPECT_THAT(errorOf(kMinimal, {{"vehicle.payload.camera.gimbal.pitch_limits_deg.2", "1"}}),
              HasSubstr("has 2 elements; '2' is not an index into it"));
  std::string without_goal = kMinimal;
  without_goal.erase(without_goal.find("    goal:"));
  EXPECT_THAT(errorOf(without_goal, {{"mission.goal.1", "3"}}),
              HasSubstr("has no default, so --set has no element of it to replace"));
  // A whole sequence given to --set is one scalar: the message says to set each element.
  EXPECT_THAT(errorOf(kMinimal, {{"mission.goal", "[1, 2, 3]"}}),
              HasSubstr("got '[1, 2, 3]'; --set takes one number: set each element (--set "
                        "mission.goal.0=...)"));
  EXPECT_THAT(errorOf(kMinimal, {{"vehicle.payload.camera.resolution", "[640,480]"}}),
              HasSubstr("--set vehicle.payload.camera.resolution.0=...)"));
}

TEST_F(ScenarioLoaderTest, ADocumentReadsItsScalarsAndWritesFragmentsOfItsKeys) {
  const std::string f = dir_.write(
      "s.yaml", minimalWith("  controller: {position: {kp: [4.5, 4.5, 9]}}\n"
                            "  disturbances: {wind: {mean: [1, 2, 3]}}\n"));
  const ScenarioDocument document(f, {{"controller.position.kp.1", "5"}});
  EXPECT_EQ(document.scalar("controller.position.kp.2"), "9");
  EXPECT_EQ(document.scalar("scenario.controller.position.kp.1"), "5");  // with its --set
  EXPECT_FALSE(document.scalar("controller.position.kd.0").has_value());  // left to the preset
  EXPECT_FALSE(document.scalar("controller.position.kp").has_value());    // a sequence
  EXPECT_FALSE(document.scalar("controller.position.kp.3").has_value());
  // A key inside a sequence gives the whole sequence; a map key, the maps down to it.
  EXPECT_EQ(document.fragment({{"controller.position.kp.0", "7"}, {"sim.max_time", "30"}}),
            "controller:\n  position:\n    kp: [7, 5, 9]\nsim:\n  max_time: 30\n");
}

TEST_F(ScenarioLoaderTest, ADocumentBuildsRunsWithoutReadingAnyFileAgain) {
  const std::string f =
      dir_.write("s.yaml", minimalWith("  disturbances: {wind: {mean: [1, 2, 3]}}\n"));
  const ScenarioDocument document(f, {{"sim.seed", "7"}});
  const Scenario direct = loadScenario(f, {{"sim.seed", "7"}, {"disturbances.wind.mean.0", "4"}});
  // The scenario and its world change on disk (the world disappears): runs do not.
  dir_.write("s.yaml", minimalWith("  disturbances: {wind: {mean: [9, 9, 9]}}\n"));
  std::filesystem::remove(dir_.path() / "world.yaml");
  const Scenario run = document.instantiate({{"disturbances.wind.mean.0", "4"}});
  EXPECT_EQ(run.disturbances.wind.mean_mps, Eigen::Vector3d(4, 2, 3));
  EXPECT_EQ(run.disturbances.wind.mean_mps, direct.disturbances.wind.mean_mps);
  EXPECT_EQ(run.sim.seed, 7u);
  EXPECT_EQ(run.world.name, direct.world.name);
  EXPECT_EQ(document.base().disturbances.wind.mean_mps, Eigen::Vector3d(1, 2, 3));
  // A value the scenario refuses names the value given, and the file at its line.
  try {
    document.instantiate({{"sim.max_time", "-1"}});
    FAIL() << "a negative max_time was accepted";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), StartsWith("--set sim.max_time=-1: error: scenario.sim.max_time"));
  }
  try {
    document.instantiate({{"mission.type", "fly"}});
    FAIL() << "an unknown mission type was accepted";
  } catch (const LoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--set mission.type=fly"));
  }
}

TEST_F(ScenarioLoaderTest, SetValuesAreValidatedAndNamedInTheError) {
  EXPECT_THAT(errorOf(kMinimal, {{"sim.physics_hz", "abc"}}),
              AllOf(StartsWith("--set sim.physics_hz=abc: error: scenario.sim.physics_hz: "
                               "expected an integer"),
                    HasSubstr("(applied to " + file("scenario.yaml") + ")")));
  EXPECT_THAT(errorOf(kMinimal, {{"sim.sed", "3"}}),
              AllOf(StartsWith("--set sim.sed=3: error: "), HasSubstr("did you mean 'seed'?")));
  EXPECT_THAT(errorOf(kMinimal, {{"mission.start.5", "3"}}),
              HasSubstr("'scenario.mission.start' has 3 elements"));
  EXPECT_THAT(errorOf(kMinimal, {{"mission.type.x", "3"}}), HasSubstr("is a value, not a section"));
}

TEST(ParseOverride, NeedsKeyAndEquals) {
  EXPECT_EQ(parseOverride("a.b=c=d").value, "c=d");
  EXPECT_THROW(parseOverride("novalue"), LoadError);
  EXPECT_THROW(parseOverride("=3"), LoadError);
}

}  // namespace
}  // namespace uavsim::sim

namespace uavsim::sim {
namespace {

TEST_F(ScenarioLoaderTest, VehicleAeroAndBatteryKeys) {
  const Scenario d = loadScenario(dir_.write("d.yaml", kMinimal));
  EXPECT_EQ(d.vehicle.aero.model, AeroModel::kFull);  // the f450's default
  ASSERT_TRUE(d.vehicle.battery);
  EXPECT_EQ(d.vehicle.battery->cells, 4);
  EXPECT_DOUBLE_EQ(d.vehicle.battery->capacity_Ah, 5.0);
  const Scenario s = loadScenario(
      dir_.write("s.yaml", minimalWith("  vehicle: {aero: {model: body_drag_only, flapping: 0},"
                                       " battery: {capacity_mah: 4000, cells: 6},"
                                       " rotor_inertia: 0}\n")));
  EXPECT_EQ(s.vehicle.aero.model, AeroModel::kBodyDragOnly);
  EXPECT_EQ(s.vehicle.aero.flapping_kgm_per_rad, 0.0);
  EXPECT_DOUBLE_EQ(s.vehicle.battery->capacity_Ah, 4.0);
  EXPECT_EQ(s.vehicle.battery->cells, 6);
  EXPECT_EQ(s.vehicle.rotor_inertia_kgm2, 0.0);
  const Scenario none = loadScenario(dir_.write("n.yaml", kMinimal), {{"vehicle.battery", "none"}});
  EXPECT_FALSE(none.vehicle.battery);
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {aero: {model: rotor}}\n")),
              HasSubstr("expected one of full, body_drag_only, got 'rotor'"));
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {battery: empty}\n")),
              HasSubstr("expected none or a map of battery fields"));
  EXPECT_THAT(errorOf(minimalWith("  vehicle: {battery: {motor_efficiency: 1.5}}\n")),
              HasSubstr("scenario.vehicle.battery.motor_efficiency"));
}

}  // namespace
}  // namespace uavsim::sim

namespace uavsim::sim {
namespace {

// Steps far below the world's size: RRT-Connect's connect loop and the motion check would run
// between two looks at the time limit for ever (range 1e-9 m was still planning, against a 1 s
// limit, when killed after 150 s).
TEST_F(ScenarioLoaderTest, SamplingStepsAreBoundedByTheWorldsSize) {
  // The diagonal of 100 x 100 x 50 m is 150 m: the least step is 1e-4 of it, 0.015 m.
  const auto with = [](const std::string& type, const std::string& ompl) {
    return minimalWith("  planner: {type: " + type + ", ompl: {" + ompl + "}}\n");
  };
  EXPECT_NO_THROW(loadScenario(
      dir_.write("a.yaml", with("rrt_connect", "range: 0.0151, motion_resolution: 0.0151"))));
  EXPECT_NO_THROW(loadScenario(dir_.write("b.yaml", with("rrt_star", "range: 0"))));  // OMPL's
  EXPECT_THAT(errorOf(with("rrt_connect", "range: 0.0149")),
              HasSubstr("scenario.planner.ompl.range: a step of 0.0149 m over the world's "
                        "diagonal of 150 m takes up to 10067 steps"));
  EXPECT_THAT(errorOf(with("bit_star", "motion_resolution: 1e-9")),
              HasSubstr("scenario.planner.ompl.motion_resolution: a step of 1e-09 m"));
  // A* does not read them.
  EXPECT_NO_THROW(loadScenario(dir_.write("c.yaml", with("astar", "range: 1e-9"))));
}

// What a flight costs beyond its steps is estimated at load: a range sensor's beams and the
// moving obstacles' steps (1e6 beams at 1000 Hz for 90 s was some 42 hours).
TEST_F(ScenarioLoaderTest, BeamsAndMovingObstaclesOfAFlightAreBounded) {
  const auto lidar = [](int max_time_s) {
    return minimalWith("  sim: {max_time: " + std::to_string(max_time_s) +
                       "}\n  disturbances: {sensors: {range: {type: lidar, horizontal_beams: "
                       "1000, vertical_beams: 1000, rate_hz: 10}}}\n");
  };
  EXPECT_NO_THROW(loadScenario(dir_.write("a.yaml", lidar(100))));  // 1e9 beams, under 2^30
  EXPECT_THAT(errorOf(lidar(120)),
              HasSubstr("scenario.disturbances.sensors.range.rate_hz: beams per scan x rate_hz x "
                        "sim.max_time is 1.2e9 beams cast in one flight"));
  // 2^32 obstacle steps: 1e7 physics steps (1e4 s at 1000 Hz) take at most 429 obstacles.
  const auto birds = [](int count) {
    std::string yaml =
        "  sim: {max_time: 10000, log_hz: 50}\n  disturbances:\n"
        "    dynamic_obstacles:\n";
    for (int i = 0; i < count; ++i) {
      yaml += "      - {name: b" + std::to_string(i) +
              ", sphere: {radius: 0.5}, waypoints: [[50, 50, 20], [60, 50, 20]]}\n";
    }
    return minimalWith(yaml);
  };
  EXPECT_NO_THROW(loadScenario(dir_.write("b.yaml", birds(429))));
  EXPECT_THAT(errorOf(birds(430)),
              HasSubstr("scenario.disturbances.dynamic_obstacles: 430 moving obstacles x "
                        "sim.max_time x physics_hz is 4.3e9 obstacle steps"));
}

// yaml-cpp keeps some 180 bytes a byte of text: a 22 MB file ran out of memory (exit 1).
TEST_F(ScenarioLoaderTest, AYamlFileIsBoundedInSize) {
  std::string yaml = kMinimal;
  yaml += "# " + std::string(8000000 - yaml.size(), 'x') + "\n";
  EXPECT_THAT(errorOf(yaml), HasSubstr("scenario.yaml: error: the file is about 8 MB; a YAML file "
                                       "may hold about 8 MB"));
  yaml.resize(8000000 - 1);
  yaml.back() = '\n';
  EXPECT_NO_THROW(loadScenario(dir_.write("fits.yaml", yaml)));
}

// A variation a batch would silently overwrite (the per-run seed) or give twice is refused.
TEST_F(ScenarioLoaderTest, AVariationOfTheSeedOrOfOneKeyTwiceIsRefused) {
  EXPECT_THAT(
      errorOf(minimalWith("  monte_carlo: {runs: 4, variations: [{path: sim.seed, choice: [1, "
                          "2]}]}\n")),
      HasSubstr("monte_carlo.variations.0.path: each run's seed comes from monte_carlo.seed"));
  EXPECT_THAT(errorOf(minimalWith("  monte_carlo: {runs: 4, variations: [{path: vehicle.mass, "
                                  "uniform: [2, 3]}, {path: scenario.vehicle.mass, uniform: "
                                  "[2, 4]}]}\n")),
              HasSubstr("monte_carlo.variations.1.path: 'scenario.vehicle.mass' is varied twice"));
}

TEST_F(ScenarioLoaderTest, ReplanningIsOffByDefaultAndReadsItsKeys) {
  const Scenario d = loadScenario(dir_.write("d.yaml", kMinimal));
  EXPECT_FALSE(d.replanning.enabled);
  EXPECT_EQ(d.replanning.rate_hz, 5.0);
  EXPECT_EQ(d.replanning.horizon_s, 4.0);
  const std::string lidar = "  disturbances: {sensors: {range: {type: lidar}}}\n";
  const Scenario s = loadScenario(dir_.write(
      "s.yaml", minimalWith(lidar + "  replanning: {enabled: true, rate_hz: 10, horizon_s: 3, "
                                    "planning_allowance_s: 0.1, blocked_timeout_s: 2}\n")));
  EXPECT_TRUE(s.replanning.enabled);
  EXPECT_EQ(s.replanning.rate_hz, 10.0);
  EXPECT_EQ(s.replanning.horizon_s, 3.0);
  EXPECT_EQ(s.replanning.planning_allowance_s, 0.1);
  EXPECT_EQ(s.replanning.blocked_timeout_s, 2.0);
  // --set reaches a block the file does not have.
  EXPECT_TRUE(
      loadScenario(dir_.write("o.yaml", minimalWith(lidar)), {{"replanning.enabled", "true"}})
          .replanning.enabled);
  // Without a range sensor the map it watches never changes: refused, not a silent no-op.
  EXPECT_THAT(errorOf(minimalWith("  replanning: {enabled: true}\n")),
              HasSubstr("scenario.replanning.enabled: re-planning watches the map a range sensor "
                        "builds"));
}

TEST_F(ScenarioLoaderTest, ReplanningErrorsNameTheKey) {
  EXPECT_THAT(errorOf(minimalWith("  replanning: {rate_hz: 0}\n")),
              ::testing::HasSubstr("scenario.replanning.rate_hz"));
  EXPECT_THAT(errorOf(minimalWith("  replanning: {horizon: 3}\n")),
              ::testing::HasSubstr("unknown key 'horizon'"));
  EXPECT_THAT(errorOf(minimalWith("  replanning: {rate_hz: 1000}\n")),
              ::testing::HasSubstr("sim.control_hz"));
}

TEST_F(ScenarioLoaderTest, MpcPresetAndItsKeys) {
  const Scenario s = loadScenario(dir_.write("s.yaml", minimalWith(R"(  controller:
    preset: mpc
    max_tilt_deg: 20
    mpc: {horizon_steps: 12, step: 0.15, solve_hz: 500, max_climb_speed: 2, max_descent_speed: 1,
          max_vertical_accel: 3}
)")));
  EXPECT_EQ(s.controller.preset, ControllerPreset::kMpc);
  // The MPC keeps the cascade's inner loops.
  EXPECT_EQ(s.controller.gains.rate.kp, control::cascadePreset().rate.kp);
  const control::MpcParams& m = s.controller.mpc;
  EXPECT_EQ(m.horizon_steps, 12);
  EXPECT_DOUBLE_EQ(m.step_s, 0.15);
  EXPECT_DOUBLE_EQ(m.solve_period_s, 1.0 / 500.0);
  EXPECT_DOUBLE_EQ(m.max_climb_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(m.max_descent_speed_mps, 1.0);
  EXPECT_DOUBLE_EQ(m.max_up_accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(m.max_down_accel_mps2, 3.0);
  // 20 degrees of tilt at hover thrust: g tan(20 deg) = 3.569 m/s^2, below the default 6.
  EXPECT_NEAR(m.max_horizontal_accel_mps2, 9.80665 * std::tan(20.0 * std::numbers::pi / 180.0),
              1e-12);

  EXPECT_THAT(errorOf(minimalWith("  controller: {mpc: {horizon_steps: 10}}\n")),
              HasSubstr("controller.mpc applies only with controller.preset: mpc"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {preset: mpc, mpc: {horizon_steps: 0}}\n")),
              HasSubstr("scenario.controller.mpc.horizon_steps"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {preset: mpc, mpc: {solve_hz: 0}}\n")),
              HasSubstr("scenario.controller.mpc.solve_hz: expected a rate in (0, 10000] Hz"));
  EXPECT_THAT(errorOf(minimalWith("  controller: {preset: mpc, mpc: {step: 0}}\n")),
              HasSubstr("scenario.controller.mpc.step: expected a finite number > 0, got 0"));
}

TEST_F(ScenarioLoaderTest, VisualSensingPresetReplacesTheGpsWithTheCamera) {
  const Scenario d = loadScenario(dir_.write("d.yaml", minimalWith(R"(  controller: {estimator: ekf}
  disturbances:
    sensors:
      preset: visual
      gps: {sigma: 0.5}
)")));
  const GpsParams camera = visualPositionFix();
  EXPECT_EQ(d.disturbances.sensors.preset, SensingPreset::kVisual);
  EXPECT_DOUBLE_EQ(d.disturbances.sensors.gps.rate_hz, camera.rate_hz);
  EXPECT_DOUBLE_EQ(d.disturbances.sensors.gps.latency_s, camera.latency_s);
  EXPECT_DOUBLE_EQ(d.disturbances.sensors.gps.sigma_m, camera.sigma_m);  // not the gps block's
  EXPECT_DOUBLE_EQ(d.disturbances.sensors.gps.sigma_per_m, camera.sigma_per_m);
  EXPECT_DOUBLE_EQ(d.disturbances.sensors.gps.dropout_probability, camera.dropout_probability);

  const Scenario s = loadScenario(dir_.write("s.yaml", minimalWith(R"(  controller: {estimator: ekf}
  disturbances:
    sensors:
      preset: visual
      visual: {rate_hz: 30, latency: 0.05, sigma: 0.01, sigma_per_m: 0.02, dropout: 0.1,
               dropout_mean_frames: 3}
)")));
  const GpsParams& g = s.disturbances.sensors.gps;
  EXPECT_DOUBLE_EQ(g.rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(g.latency_s, 0.05);
  EXPECT_DOUBLE_EQ(g.sigma_m, 0.01);
  EXPECT_DOUBLE_EQ(g.sigma_per_m, 0.02);
  EXPECT_DOUBLE_EQ(g.dropout_probability, 0.1);
  EXPECT_DOUBLE_EQ(g.dropout_mean_fixes, 3.0);

  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {visual: {rate_hz: 30}}}\n")),
              HasSubstr("apply only with disturbances.sensors.preset: visual"));
  EXPECT_THAT(
      errorOf(minimalWith("  controller: {estimator: ekf}\n  disturbances: {sensors: "
                          "{preset: visual, visual: {dropout: 1}}}\n")),
      HasSubstr("scenario.disturbances.sensors.visual.dropout: expected a number in [0, 1), "
                "got 1"));
  // Without the EKF the camera's fixes reach nothing: the flight was the plain one, bit for bit.
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {preset: visual}}\n")),
              HasSubstr("scenario.yaml:8:36: error: scenario.disturbances.sensors.preset: the "
                        "visual preset's camera fixes are fused by the EKF: it needs "
                        "controller.estimator: ekf"));
  // The EKF fuses a late fix from the steps it keeps, at most 1 s of them.
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {gps: {latency: 1.5}}}\n")),
              HasSubstr("scenario.disturbances.sensors.gps.latency: expected a number in [0, 1], "
                        "got 1.5"));
  EXPECT_THAT(
      errorOf(minimalWith("  controller: {estimator: ekf}\n  disturbances: {sensors: "
                          "{preset: visual, visual: {latency: 2}}}\n")),
      HasSubstr("scenario.disturbances.sensors.visual.latency: expected a number in [0, 1], "
                "got 2"));
  EXPECT_THAT(errorOf(minimalWith("  disturbances: {sensors: {preset: camera}}\n")),
              HasSubstr("expected one of gps, visual, got 'camera'"));
}

// The random obstacles are named random_1 .. random_<count>: a world object of such a name
// passed validate and run, and every batch run then failed "error" (two physics objects of one
// name, an internal error for run --batch-run 0).
TEST_F(ScenarioLoaderTest, NamesOfTheRandomObstaclesAreNotTakenAlready) {
  dir_.write("named.yaml", std::string(kWorld) +
                               "  objects:\n    - {name: random_2, box: {size: [1, 1, 1]}, "
                               "position: [50, 50, 0.5]}\n");
  const auto with = [](int count, const std::string& extra = "") {
    return std::string(R"(scenario:
  name: s
  world: named.yaml
  mission: {type: goto, start: [10, 10, 10], goal: [20, 10, 10]}
)") + extra +
           "  monte_carlo:\n    obstacles: {count: " + std::to_string(count) +
           ", sphere: {radius: 0.5}, region: {min: [30, 30, 5], max: [60, 60, 5]}}\n";
  };
  EXPECT_THAT(errorOf(with(2)),
              HasSubstr("scenario.yaml:6:24: error: scenario.monte_carlo.obstacles.count: the "
                        "random obstacles are named random_1 to random_2, and 'random_2' already "
                        "names a world object (world field, "));
  EXPECT_NO_THROW(loadScenario(dir_.write("one.yaml", with(1))));  // random_1 only
  dir_.write("plain.yaml", kWorld);
  const std::string moving =
      "  disturbances:\n    dynamic_obstacles:\n      - {name: random_1, sphere: {radius: "
      "0.2}, waypoints: [[5, 5, 5]]}\n";
  std::string yaml = with(3, moving);
  yaml.replace(yaml.find("named.yaml"), 10, "plain.yaml");
  EXPECT_THAT(errorOf(yaml), HasSubstr("'random_1' already names a dynamic obstacle"));
}

TEST_F(ScenarioLoaderTest, CameraAndInspectionKeyErrorsNameTheFileLineColumnKeyAndWhatIsExpected) {
  struct Case {
    const char* extra;
    const char* at;  // line:col of the value at fault
    const char* message;
  };
  const Case cases[] = {
      {"  vehicle: {payload: {camera: {hfov_deg: 200}}}\n", "8:42",
       "scenario.vehicle.payload.camera.hfov_deg: expected a number in (0, 180), got 200"},
      {"  vehicle: {payload: {camera: {resolution: [0, 3888]}}}\n", "8:45",
       "scenario.vehicle.payload.camera.resolution.0: expected a positive number, got 0"},
      {"  vehicle: {payload: {camera: {resolution: [5184]}}}\n", "8:44",
       "scenario.vehicle.payload.camera.resolution: expected a sequence of 2 numbers"},
      {"  vehicle: {payload: {camera: {exposure_s: 0}}}\n", "8:44",
       "scenario.vehicle.payload.camera.exposure_s: expected a number in (0, 1], got 0"},
      {"  vehicle: {payload: {camera: {rate_hz: 5000}}}\n", "8:41",
       "scenario.vehicle.payload.camera.rate_hz: expected a number in [0.001, 1000], got 5000"},
      {"  vehicle: {payload: {camera: {mount: tripod}}}\n", "8:39",
       "scenario.vehicle.payload.camera.mount: expected one of gimbal, fixed, got 'tripod'"},
      {"  vehicle: {payload: {camera: {hfov: 30}}}\n", "8:32",
       "scenario.vehicle.payload.camera.hfov: unknown key 'hfov'; expected one of: resolution, "
       "hfov_deg"},
      {"  vehicle: {payload: {camera: {mount: fixed, gimbal: {rate_limit_dps: 90}}}}\n", "8:54",
       "scenario.vehicle.payload.camera.gimbal: a fixed camera has no gimbal"},
      {"  vehicle: {payload: {camera: {gimbal: {point_at: sky}}}}\n", "8:51",
       "scenario.vehicle.payload.camera.gimbal.point_at: expected one of mission, conductors, "
       "nearest_target, along_track, nearest_unseen, got 'sky'"},
      {"  vehicle: {payload: {camera: {gimbal: {pitch_limits_deg: [60, 10]}}}}\n", "8:59",
       "scenario.vehicle.payload.camera.gimbal.pitch_limits_deg: expected [lowest, highest] "
       "pitch, lowest first"},
      {"  vehicle: {payload: {camera: {gimbal: {rate_limit_dps: 0}}}}\n", "8:57",
       "scenario.vehicle.payload.camera.gimbal.rate_limit_dps: expected a positive number, got 0"},
      {"  sim: {physics_hz: 500, control_hz: 250}\n"
       "  vehicle: {payload: {camera: {rate_hz: 600}}}\n",
       "9:41",
       "scenario.vehicle.payload.camera.rate_hz: a camera takes at most one frame a physics "
       "step: at most sim.physics_hz"},
      {"  inspection: {gsd_mm: 3}\n", "8:15",
       "scenario.inspection: inspection scores a camera's frames: add vehicle.payload.camera"},
      {"  vehicle: {payload: {camera: {}}}\n  inspection: {gsd_mm: 0}\n", "9:24",
       "scenario.inspection.gsd_mm: expected a positive number, got 0"},
      {"  vehicle: {payload: {camera: {}}}\n  inspection: {max_incidence_deg: 95}\n", "9:35",
       "scenario.inspection.max_incidence_deg: expected [0, 90], got 95"},
      {"  vehicle: {payload: {camera: {}}}\n  inspection: {max_blur_px: -1}\n", "9:29",
       "scenario.inspection.max_blur_px: expected a positive number, got -1"},
      {"  vehicle: {payload: {camera: {}}}\n  inspection: {gsd: 3}\n", "9:16",
       "scenario.inspection.gsd: unknown key 'gsd'; expected one of: gsd_mm, max_incidence_deg, "
       "max_blur_px"},
  };
  for (const Case& c : cases) {
    EXPECT_THAT(errorOf(minimalWith(c.extra)),
                StartsWith(file("scenario.yaml") + ":" + c.at + ": error: " + c.message))
        << c.extra;
  }
}

TEST_F(ScenarioLoaderTest, AnInspectFlagThatIsNoBooleanAndTooManySamplesAreLocatedErrors) {
  dir_.write("pylon.yaml", std::string(kWorld) +
                               "  objects:\n    - {name: pylon, class: tower, box: {size: [1, 1, "
                               "10]}, position: [50, 50, 5], inspect: maybe}\n");
  std::string yaml = minimalWith("  vehicle: {payload: {camera: {}}}\n");
  yaml.replace(yaml.find("world.yaml"), 10, "pylon.yaml");
  EXPECT_THAT(errorOf(yaml), StartsWith(file("pylon.yaml") +
                                        ":6:92: error: world.objects.0.inspect: expected true or "
                                        "false, got 'maybe'"));
  // 900 x 900 m of slab at 4 samples a square metre: 6.5e6, above the 2^21 bound, which is
  // checked before a sample is drawn and named at the camera that would score them.
  dir_.write("slab.yaml",
             "world:\n  name: slab\n  bounds: {min: [0, 0, 0], max: [1000, 1000, 50]}\n"
             "  ground: {height: 0.0}\n  objects:\n    - {name: slab, class: tower, box: {size: "
             "[900, 900, 2]}, position: [500, 500, 30]}\n");
  yaml.replace(yaml.find("pylon.yaml"), 10, "slab.yaml");
  EXPECT_THAT(errorOf(yaml),
              StartsWith(file("scenario.yaml") +
                         ":8:31: error: scenario.vehicle.payload.camera: the inspection targets of "
                         "world '" +
                         file("slab.yaml") +
                         "' would take 6.5e6 surface samples, above the limit "
                         "of 2.1e6"));
}

}  // namespace
}  // namespace uavsim::sim
