#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/mission/world_model.h"
#include "sim/scenario/override.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// Run seeds. Run `index` (0-based) of a batch with base seed `base_seed` flies with
//   sim.seed = splitmix64(base_seed + 0x9e3779b97f4a7c15 * (index + 1))   (mod 2^64),
// splitmix64 the finaliser of random_streams.h: neighbouring indices and neighbouring
// base seeds give unrelated seeds, and the seed depends on nothing but the two numbers
// (not on --jobs, shards or order). Every random source of the run then draws from its
// own stream of that seed (random_streams.h), and so does the sampling below.
std::uint64_t runSeed(std::uint64_t base_seed, std::int64_t index);

// A deterministic generator of doubles in [0, 1) from one stream seed: splitmix64 in
// counter mode, 53 bits per draw. Its own code, not <random>'s distributions, so the
// same seed gives the same numbers on every standard library.
class StreamRandom {
 public:
  explicit StreamRandom(std::uint64_t seed) : state_(seed) {}
  double uniform01();
  double uniform(double lo, double hi);
  double normal(double mean, double sigma);  // Box-Muller
  std::uint64_t below(std::uint64_t n);      // uniform integer in [0, n), n > 0

 private:
  std::uint64_t state_;
};

// One sampled value as the `--set` override that applies it.
// Variation `path` draws from stream streamSeed(run_seed, "variation:" + path), so
// adding or removing a variation never changes another's values. Numbers are written
// with 17 significant digits, so they read back as the very double drawn. A truncated
// normal redraws until the value lies in [lo, hi] (at most 10000 draws).
// Throws std::runtime_error when a truncated normal finds no value in its interval.
Override sampleVariation(const Variation& variation, std::uint64_t run_seed);
std::vector<Override> sampleVariations(const MonteCarloParams& mc, std::uint64_t run_seed);

// The random obstacles of a run, from stream streamSeed(run_seed, "obstacles"), placed
// by rejection sampling (RandomObstacles in scenario.h says where they may go).
// `scenario` gives the start, the goal and the radii to keep clear. Throws
// std::runtime_error naming the parameters to relax when an obstacle cannot be placed
// in 1000 attempts.
std::vector<WorldObject> generateObstacles(const RandomObstacles& params, const Scenario& scenario,
                                           std::uint64_t run_seed);

// Everything that defines run `index` of a batch.
struct MonteCarloRun {
  std::int64_t index = 0;
  std::uint64_t seed = 0;
  std::vector<Override> sampled;  // the variations' values, in variation order
  Scenario scenario;              // validated, with its random obstacles in its world
};

// What every run of a batch is built from, once per batch: the scenario file read once with
// its --set values (ScenarioDocument), the base scenario with its mission geometry, and the
// clearance geometry (FCL BVHs) of its world, which the runs' mission checks and flights
// share. `uavsim run --batch-run K` and `uavsim batch` both build their runs here.
class MonteCarloSource {
 public:
  // Throws LoadError as loadMission() does.
  MonteCarloSource(const std::string& path, const std::vector<Override>& sets,
                   const LoadOptions& options = {});
  // The same from the text `document` read, with `sets` instead of its --set values.
  MonteCarloSource(const ScenarioDocument& document, const std::vector<Override>& sets);

  const Scenario& base() const { return base_; }
  // The model of base().world (its clearance geometry, grids and range scene, each built once),
  // which resolved the mission of the base and of every run in the same world.
  const std::shared_ptr<const WorldModel>& worldModel() const { return world_; }
  // Whether every run flies in base().world (no random obstacles, no world file drawn).
  bool runsShareWorld() const;
  // The model `run` flies in: worldModel() when the runs share the world; when they add random
  // obstacles to it, one of the run's world that shares the base's range scene; otherwise none
  // (the flight builds its own).
  std::shared_ptr<const WorldModel> worldModelOf(const MonteCarloRun& run) const;

  // Run `index`: samples the variations, builds the scenario with the sampled values and
  // sim.seed as more --set values (so each is validated like a value in the file; without
  // variations the base is copied instead), resolves its mission geometry and adds the
  // random obstacles. Safe to call from several threads at once. Throws LoadError for a
  // sampled value the scenario does not accept and std::runtime_error as the samplers do.
  MonteCarloRun run(std::int64_t index) const;
  // A draw from the batch's distribution with any seed (the Python environments' episodes):
  // run(index) is sampleRun(runSeed(base().monte_carlo.seed, index)) with its index. `seed`
  // draws the variations and the random obstacles and is the run's sim.seed; `extra` are
  // --set values applied after the sampled ones (validated the same way), before the seed.
  MonteCarloRun sampleRun(std::uint64_t seed, const std::vector<Override>& extra = {}) const;
  // The scenario as loaded, with `extra` applied: what `uavsim run` flies (no sampling).
  Scenario scenario(const std::vector<Override>& extra = {}) const;

 private:
  // A variation whose values the scenario refuses would fail every run as an error: refused
  // before the first run instead, as a load error at the variation (exit 2).
  void checkVariations() const;
  // The mission's geometry against the run's world (the base's clearance geometry when it is
  // the base's world); `keys`: where the document wrote s's mission keys.
  void resolveGeometry(Scenario& s, const MissionKeys& keys) const;

  ScenarioDocument document_;
  Scenario base_;
  std::shared_ptr<const WorldModel> world_;
};

}  // namespace uavsim::sim
