#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace uavsim::sim {

// What the batch report needs of one run: a plain copy of its summary numbers, so the
// report does not depend on how a batch stores its runs.
struct BatchRunMetrics {
  int run = 0;
  std::uint64_t seed = 0;
  bool success = false;
  std::string failure;  // the contract's reason ("collision", "timeout", ...); empty on success
  double tracking_rmse_m = 0.0;
  double tracking_max_m = 0.0;
  std::optional<double> min_clearance_m;  // none when the world had nothing to be near
  std::string min_clearance_object;
  double energy_wh = 0.0;
  // Landing missions: touchdown point minus pad centre (x, y), metres.
  std::optional<Eigen::Vector2d> touchdown_error_m;
  std::string replay_command;  // the command that replays this run alone
  // The value each varied parameter drew (BatchReportInput::sample_paths), as runs.csv
  // has it: a number, or a choice's text; empty when the run threw before sampling.
  std::vector<std::string> samples;
  // Every metric of the run (BatchReportInput::metric_names); none where null.
  std::vector<std::optional<double>> metrics;
};

// A vehicle the batch flies, as manifest.json's `vehicle` and the report give it.
struct BatchVehicle {
  std::string value;   // the runs' vehicle.preset: a preset's name or a preset file
  std::string preset;  // the parameters' preset (VehicleParams::preset)
  double mass_kg = 0.0;
  double arm_length_m = 0.0;
  double rotor_radius_m = 0.0;
  double max_rotor_thrust_N = 0.0;   // per rotor
  std::optional<int> battery_cells;  // none: vehicle.battery none
  std::optional<double> battery_capacity_mah;
};

struct BatchReportInput {
  std::string scenario;  // its name
  std::string scenario_file;
  std::string world;                       // its name
  std::string command;                     // the command that reproduces the batch
  double min_clearance_threshold_m = 0.5;  // success.min_clearance, marked on its histogram
  std::vector<std::string> sample_paths;   // the varied parameters (runs.csv's sample:<path>)
  std::vector<std::string> metric_names;   // runs.csv's metric columns, in its order
  std::vector<std::string> timing_metrics;  // those of them that measure the machine
  // The base scenario's vehicle, or one per value of a choice of vehicle.preset.
  std::vector<BatchVehicle> vehicles;
  std::vector<BatchRunMetrics> runs;
  std::string overlay_glb;  // batchSceneGlb() of the flown paths; empty: no 3D overlay
};

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// The Wilson score interval at 95 % (z = 1.959964) for `successes` out of `n` trials;
// [0, 1] for n = 0. Throws std::invalid_argument unless 0 <= successes <= n.
Interval wilsonInterval95(int successes, int n);

// report.html of a batch, self-contained and offline: success rate with its Wilson
// interval, the vehicle's parameters (one row per vehicle), failures by reason, histograms of
// flight time, tracking RMSE, maximum tracking error, minimum clearance and energy, the percentiles
// (p50, p95) of every metric, a scatter of two metrics (chosen in the page; flight time against
// tracking RMSE with scripts off), the re-plans and stalls per run and the minimum clearance per
// object class when the runs have them, a scatter of touchdown errors when any run landed, the
// sensitivity to every varied parameter (outcome against the sampled value: each run a
// point, success up, failure down, and the success rate in bins of the value with its
// Wilson interval; a table per choice for text values), the worst runs (failures first,
// then the smallest minimum clearance) with their sampled values and the commands that
// replay them, and with `overlay_glb` a 3D view of the flown paths (viewer_html.h). Every
// string is escaped.
std::string batchReportHtml(const BatchReportInput& input);

}  // namespace uavsim::sim
