#include "sim/batch/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "sim/base/random_streams.h"
#include "sim/mission/mission_geometry.h"
#include "sim/scenario/load_error.h"

namespace uavsim::sim {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;
constexpr int kMaxTruncatedDraws = 10000;
constexpr int kMaxPlacementAttempts = 1000;

std::string exactText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// Distance from p_W to the obstacle's surface; 0 inside. A mesh counts as its box.
double distanceToObstacle(const WorldObject& o, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_O = o.X_WO.inverse() * p_W;
  return std::visit(
      [&](const auto& shape) -> double {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, BoxShape>) {
          const Eigen::Vector3d half = 0.5 * shape.size_m;
          return (p_O.cwiseAbs() - half).cwiseMax(0.0).norm();
        } else if constexpr (std::is_same_v<T, SphereShape>) {
          return std::max(0.0, p_O.norm() - shape.radius_m);
        } else if constexpr (std::is_same_v<T, CylinderShape>) {
          const double radial = std::max(0.0, p_O.head<2>().norm() - shape.radius_m);
          const double axial = std::max(0.0, std::abs(p_O.z()) - 0.5 * shape.height_m);
          return std::hypot(radial, axial);
        } else if constexpr (std::is_same_v<T, MeshShape>) {
          Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300);
          Eigen::Vector3d hi = -lo;
          for (const Eigen::Vector3d& v : shape.mesh->vertices_m) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
          }
          const Eigen::Vector3d c = 0.5 * (lo + hi);
          return ((p_O - c).cwiseAbs() - 0.5 * (hi - lo)).cwiseMax(0.0).norm();
        } else {
          return 0.0;  // voxels are not generated
        }
      },
      o.shape);
}

}  // namespace

std::uint64_t runSeed(std::uint64_t base_seed, std::int64_t index) {
  return splitmix64(base_seed + kGolden * (static_cast<std::uint64_t>(index) + 1));
}

double StreamRandom::uniform01() {
  // The SplitMix64 generator: output i is splitmix64(seed + i * golden).
  const std::uint64_t x = state_;
  state_ += kGolden;
  return static_cast<double>(splitmix64(x) >> 11) * 0x1.0p-53;
}

double StreamRandom::uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

double StreamRandom::normal(double mean, double sigma) {
  const double u1 = 1.0 - uniform01();  // (0, 1]: log stays finite
  const double u2 = uniform01();
  return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::uint64_t StreamRandom::below(std::uint64_t n) {
  return static_cast<std::uint64_t>(uniform01() * static_cast<double>(n)) % n;
}

Override sampleVariation(const Variation& v, std::uint64_t run_seed) {
  StreamRandom random(streamSeed(run_seed, std::string(streams::kVariationPrefix) + v.path));
  switch (v.kind) {
    case Variation::Kind::kUniform:
      return {v.path, exactText(v.a == v.b ? v.a : random.uniform(v.a, v.b))};
    case Variation::Kind::kNormal: {
      if (!v.truncate) return {v.path, exactText(random.normal(v.a, v.b))};
      for (int i = 0; i < kMaxTruncatedDraws; ++i) {
        const double x = random.normal(v.a, v.b);
        if (x >= v.truncate->first && x <= v.truncate->second) return {v.path, exactText(x)};
      }
      throw std::runtime_error("monte_carlo variation '" + v.path +
                               "': no value of the normal distribution fell inside 'truncate' "
                               "in 10000 draws; widen truncate or move it towards the mean");
    }
    case Variation::Kind::kChoice:
      return {v.path, v.choices[random.below(v.choices.size())]};
  }
  return {v.path, ""};
}

std::vector<Override> sampleVariations(const MonteCarloParams& mc, std::uint64_t run_seed) {
  std::vector<Override> values;
  for (const Variation& v : mc.variations) values.push_back(sampleVariation(v, run_seed));
  return values;
}

std::vector<WorldObject> generateObstacles(const RandomObstacles& p, const Scenario& s,
                                           std::uint64_t run_seed) {
  StreamRandom random(streamSeed(run_seed, streams::kObstacles));
  std::vector<Eigen::Vector3d> keep_clear_W = {s.mission.start_W};
  if (s.mission.type == MissionType::kGoto) keep_clear_W.push_back(s.mission.goal_W);
  for (const Waypoint& w : s.mission.waypoints) keep_clear_W.push_back(w.p_W);
  if (const LandingPad* pad = s.world.findPad(s.mission.pad);
      s.mission.type == MissionType::kLand && pad != nullptr) {
    // The landing column, from the vehicle resting on the pad up to the approach point.
    const double bottom_z_m = pad->position_W.z() + s.vehicle.collision_radius_m;
    const double top_z_m = std::max(bottom_z_m, s.mission.approach_W.z());
    const int points = 1 + static_cast<int>(std::ceil((top_z_m - bottom_z_m) / 0.25));
    for (int k = 0; k <= points; ++k) {
      const double z_m = bottom_z_m + (top_z_m - bottom_z_m) * k / points;
      keep_clear_W.emplace_back(pad->position_W.x(), pad->position_W.y(), z_m);
    }
  }
  // Closer than the inflated radius the planner could not leave the start.
  const double keep_clear_m = std::max(p.keep_clear_m, planningInflation_m(s));
  std::vector<WorldObject> objects;
  for (int i = 0; i < p.count; ++i) {
    WorldObject o;
    o.name = "random_" + std::to_string(i + 1);
    o.object_class = p.object_class;
    o.shape = p.shape;
    o.known = p.known;
    bool placed = false;
    for (int attempt = 0; attempt < kMaxPlacementAttempts && !placed; ++attempt) {
      Eigen::Vector3d p_W;
      for (int k = 0; k < 3; ++k) p_W[k] = random.uniform(p.region.min_W[k], p.region.max_W[k]);
      const double yaw_rad =
          random.uniform(p.yaw_deg.first, p.yaw_deg.second) * std::numbers::pi / 180.0;
      o.X_WO = Eigen::Isometry3d::Identity();
      o.X_WO.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      o.X_WO.translation() = p_W;
      placed = true;
      for (const WorldObject& other : objects) {
        if ((other.X_WO.translation() - p_W).norm() < p.min_spacing_m) placed = false;
      }
      for (const Eigen::Vector3d& q_W : keep_clear_W) {
        if (distanceToObstacle(o, q_W) < keep_clear_m) placed = false;
      }
    }
    if (!placed) {
      // Bad input, located at its key (exit 2 for `run --batch-run`; an error run in a batch).
      p.where.fail("could not place obstacle " + std::to_string(i + 1) + " of " +
                   std::to_string(p.count) + " in " + std::to_string(kMaxPlacementAttempts) +
                   " attempts; lower count, min_spacing or keep_clear, or enlarge the region");
    }
    objects.push_back(std::move(o));
  }
  return objects;
}

MonteCarloSource::MonteCarloSource(const std::string& path, const std::vector<Override>& sets,
                                   const LoadOptions& options)
    : document_(path, sets, options),
      base_(document_.base()),
      world_(std::make_shared<const WorldModel>(base_.world)) {
  resolveMissionGeometry(base_, document_.missionKeys(), world_->clearance());
  checkVariations();
}

MonteCarloSource::MonteCarloSource(const ScenarioDocument& document,
                                   const std::vector<Override>& sets)
    : document_(document, sets),
      base_(document_.base()),
      world_(std::make_shared<const WorldModel>(base_.world)) {
  resolveMissionGeometry(base_, document_.missionKeys(), world_->clearance());
  checkVariations();
}

namespace {

// Whether a run may fly in another world file than the base's.
bool worldFileVaries(const Scenario& base) {
  for (const Variation& v : base.monte_carlo.variations) {
    if (v.path == "world" || v.path == "scenario.world") return true;
  }
  return false;
}

}  // namespace

bool MonteCarloSource::runsShareWorld() const {
  const bool obstacles = base_.monte_carlo.obstacles && base_.monte_carlo.obstacles->count > 0;
  return !obstacles && !worldFileVaries(base_);
}

std::shared_ptr<const WorldModel> MonteCarloSource::worldModelOf(const MonteCarloRun& run) const {
  if (runsShareWorld()) return world_;
  if (!worldFileVaries(base_) && base_.disturbances.sensors.range) {
    return std::make_shared<const WorldModel>(run.scenario.world, world_);
  }
  return nullptr;
}

void MonteCarloSource::resolveGeometry(Scenario& s, const MissionKeys& keys) const {
  if (s.world.file == base_.world.file) {
    resolveMissionGeometry(s, keys, world_->clearance());
  } else {
    resolveMissionGeometry(s, keys);  // a variation chose another world
  }
}

void MonteCarloSource::checkVariations() const {
  for (const Variation& v : base_.monte_carlo.variations) {
    // What the variation draws most: its middle, its mean, each of its choices.
    std::vector<std::string> values;
    switch (v.kind) {
      case Variation::Kind::kUniform:
        values.push_back(exactText(v.a + 0.5 * (v.b - v.a)));
        break;
      case Variation::Kind::kNormal:
        values.push_back(
            exactText(v.truncate ? std::clamp(v.a, v.truncate->first, v.truncate->second) : v.a));
        break;
      case Variation::Kind::kChoice:
        values = v.choices;
        break;
    }
    for (const std::string& value : values) {
      try {
        MissionKeys keys;
        Scenario s = document_.instantiate({{v.path, value}}, &keys);
        resolveGeometry(s, keys);
      } catch (const LoadError& e) {
        v.where.fail("the scenario refuses the value " + value + " this variation draws, so " +
                     "its runs would fail: " + e.what());
      }
    }
  }
}

MonteCarloRun MonteCarloSource::run(std::int64_t index) const {
  // mission.sortie: all: run i flies sortie i mod N + 1 of the base scenario's N.
  std::vector<Override> extra;
  const std::size_t sorties = base_.mission.sorties.sorties.size();
  if (base_.mission.all_sorties && sorties > 0) {
    extra.push_back(
        {"mission.sortie", std::to_string(static_cast<std::size_t>(index) % sorties + 1)});
  }
  MonteCarloRun run = sampleRun(runSeed(base_.monte_carlo.seed, index), extra);
  run.index = index;
  return run;
}

Scenario MonteCarloSource::scenario(const std::vector<Override>& extra) const {
  if (extra.empty()) return base_;
  MissionKeys keys;
  Scenario s = document_.instantiate(extra, &keys);
  resolveGeometry(s, keys);
  return s;
}

MonteCarloRun MonteCarloSource::sampleRun(std::uint64_t seed,
                                          const std::vector<Override>& extra) const {
  MonteCarloRun run;
  run.seed = seed;
  run.sampled = sampleVariations(base_.monte_carlo, run.seed);
  if (run.sampled.empty() && extra.empty()) {
    run.scenario = base_;
    run.scenario.sim.seed = run.seed;
  } else {
    std::vector<Override> overrides = run.sampled;
    overrides.insert(overrides.end(), extra.begin(), extra.end());
    overrides.push_back({"sim.seed", std::to_string(run.seed)});
    MissionKeys keys;
    run.scenario = document_.instantiate(overrides, &keys);
    resolveGeometry(run.scenario, keys);
  }
  if (base_.monte_carlo.obstacles) {
    for (WorldObject& o : generateObstacles(*base_.monte_carlo.obstacles, run.scenario, run.seed)) {
      run.scenario.world.objects.push_back(std::move(o));
    }
  }
  return run;
}

}  // namespace uavsim::sim
