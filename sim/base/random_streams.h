#pragma once

#include <cstdint>
#include <string_view>

namespace uavsim::sim {

// Every random source of a run draws from its own stream, so adding draws to one
// source never shifts another's numbers. A stream's seed is
//   splitmix64(run_seed XOR fnv1a64(stream_name)),
// fnv1a64 the 64-bit FNV-1a hash of the name's bytes and splitmix64 the finaliser of
// Steele, Lea and Flood's SplitMix64 (one step). The names in use are kStreams' (below).
std::uint64_t fnv1a64(std::string_view bytes);
std::uint64_t splitmix64(std::uint64_t x);
std::uint64_t streamSeed(std::uint64_t run_seed, std::string_view stream_name);

// The streams of a run, one name each; a family (`prefix`) is its name followed by what the run
// names (an obstacle, a leg, a varied key). Every streamSeed(run_seed, ...) of the simulator names
// one of these (tests/sim/base/random_streams_test.cc: no two collide, no user names another).
namespace streams {
inline constexpr std::string_view kPlanner = "planner";      // the first plan's planner
inline constexpr std::string_view kReplanner = "replanner";  // re-planning's plans
inline constexpr std::string_view kLegSuffix = ":leg";       // + N: a later leg of a plan
inline constexpr std::string_view kWind = "wind";            // turbulence
inline constexpr std::string_view kImu = "imu";
inline constexpr std::string_view kGps = "gps";
inline constexpr std::string_view kRange = "range";
inline constexpr std::string_view kObstacleSensor = "obstacle_sensor";
inline constexpr std::string_view kObstacles = "obstacles";  // a batch's random obstacles
inline constexpr std::string_view kInspection = "inspection";  // the targets' surface samples
// Families: + a moving obstacle's name; + a batch variation's dotted key.
inline constexpr std::string_view kObstaclePrefix = "obstacle:";
inline constexpr std::string_view kVariationPrefix = "variation:";
}  // namespace streams

struct StreamName {
  std::string_view name;
  bool prefix;  // a family: name + what the run names
  std::string_view what;
};

inline constexpr StreamName kStreams[] = {
    {streams::kPlanner, false, "the randomised planners of the first plan (ant colony, OMPL)"},
    {"planner:leg", true, "the later legs of the first plan (an inspection pass): + N"},
    {streams::kReplanner, false, "the randomised planners of a re-plan"},
    {"replanner:leg", true, "the later legs of a re-plan: + N"},
    {streams::kWind, false, "Dryden turbulence"},
    {streams::kImu, false, "the IMU's noise and bias walks"},
    {streams::kGps, false, "the GPS's noise, bias walk and dropouts"},
    {streams::kRange, false, "the range sensor's noise"},
    {streams::kObstacleSensor, false, "the obstacle sensor's noise"},
    {streams::kObstaclePrefix, true, "a moving obstacle's random walk: + its name"},
    {streams::kObstacles, false, "a batch's random obstacles"},
    {streams::kInspection, false,
     "the inspection targets' surface samples, drawn once per world with run seed 0"},
    {streams::kVariationPrefix, true, "a batch variation's draws: + its dotted key"},
};

}  // namespace uavsim::sim
