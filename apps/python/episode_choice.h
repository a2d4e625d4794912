#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/batch/monte_carlo.h"
#include "sim/scenario/override.h"

namespace uavsim::python {

// Which scenario an episode of an environment flies, from its scenario's batch distribution
// (the monte_carlo block: variations and random obstacles) as MonteCarloSource builds runs.
struct EpisodeChoice {
  enum class Kind {
    kSample,    // a draw with run seed `seed` (also its sim.seed)
    kBatchRun,  // run `run` of the batch, exactly as `uavsim batch` flies it
    kAsLoaded,  // the scenario as loaded, with its own sim.seed: what `uavsim run` flies
  };
  Kind kind = Kind::kSample;
  std::uint64_t seed = 0;
  std::int64_t run = 0;
  std::vector<sim::Override> extra;  // --set values on top (validated like the file's)
};

// The run of `choice` (index -1 unless a batch run). Throws LoadError for a run outside the
// batch's runs or a refused value, std::runtime_error as the obstacle sampler does.
sim::MonteCarloRun episodeRun(const sim::MonteCarloSource& source, const EpisodeChoice& choice);

// The world model `run` (episodeRun's of `choice`) flies in: the source's, shared by every
// episode, when the run's world is the batch's (MonteCarloSource::worldModelOf) and no extra
// value rewrote it; else none (the flight builds its own).
std::shared_ptr<const sim::WorldModel> episodeWorld(const sim::MonteCarloSource& source,
                                                    const EpisodeChoice& choice,
                                                    const sim::MonteCarloRun& run);

// A stream of 64-bit episode seeds (splitmix64): restarted by seed(), from the system's random
// device until then, so that environments not seeded differ.
class SeedStream {
 public:
  void seed(std::uint64_t seed);
  std::uint64_t next();

 private:
  std::uint64_t state_ = 0;
  bool seeded_ = false;
};

}  // namespace uavsim::python
