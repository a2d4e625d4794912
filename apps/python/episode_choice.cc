#include "apps/python/episode_choice.h"

#include <random>
#include <string>

#include "sim/base/random_streams.h"
#include "sim/scenario/load_error.h"

namespace uavsim::python {

sim::MonteCarloRun episodeRun(const sim::MonteCarloSource& source, const EpisodeChoice& c) {
  for (const sim::Override& o : c.extra) {
    if (o.key.rfind("monte_carlo.", 0) == 0) {
      throw sim::LoadError("options[\"set\"]", 0, 0,
                           o.key +
                               ": an episode draws from the scenario's monte_carlo block; "
                               "set its keys on the scenario instead");
    }
  }
  switch (c.kind) {
    case EpisodeChoice::Kind::kSample: {
      sim::MonteCarloRun run = source.sampleRun(c.seed, c.extra);
      run.index = -1;
      return run;
    }
    case EpisodeChoice::Kind::kBatchRun: {
      const int runs = source.base().monte_carlo.runs;
      if (c.run < 0 || c.run >= runs) {
        throw sim::LoadError("options[\"batch_run\"] = " + std::to_string(c.run), 0, 0,
                             "the batch has runs 0 to " + std::to_string(runs - 1) +
                                 " (monte_carlo.runs = " + std::to_string(runs) + ")");
      }
      sim::MonteCarloRun run =
          source.sampleRun(sim::runSeed(source.base().monte_carlo.seed, c.run), c.extra);
      run.index = c.run;
      return run;
    }
    case EpisodeChoice::Kind::kAsLoaded: {
      sim::MonteCarloRun run;
      run.index = -1;
      run.scenario = source.scenario(c.extra);
      run.seed = run.scenario.sim.seed;
      return run;
    }
  }
  return {};
}

std::shared_ptr<const sim::WorldModel> episodeWorld(const sim::MonteCarloSource& source,
                                                    const EpisodeChoice& choice,
                                                    const sim::MonteCarloRun& run) {
  for (const sim::Override& o : choice.extra) {
    if (o.key == "world" || o.key.rfind("world.", 0) == 0) return nullptr;
  }
  return source.worldModelOf(run);
}

void SeedStream::seed(std::uint64_t seed) {
  state_ = seed;
  seeded_ = true;
}

std::uint64_t SeedStream::next() {
  if (!seeded_) {
    std::random_device device;
    seed((static_cast<std::uint64_t>(device()) << 32) ^ device());
  }
  state_ += 0x9e3779b97f4a7c15ULL;  // the SplitMix64 sequence (monte_carlo.h's StreamRandom)
  return sim::splitmix64(state_);
}

}  // namespace uavsim::python
