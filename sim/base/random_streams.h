#pragma once

#include <cstdint>
#include <string_view>

namespace uavsim::sim {

// Every random source of a run draws from its own stream, so adding draws to one
// source never shifts another's numbers. A stream's seed is
//   splitmix64(run_seed XOR fnv1a64(stream_name)),
// fnv1a64 the 64-bit FNV-1a hash of the name's bytes and splitmix64 the finaliser of
// Steele, Lea and Flood's SplitMix64 (one step). Names in use: "planner", "wind",
// "gps", "imu", "obstacle_sensor", "obstacle:<name>" (a moving obstacle's random walk),
// "obstacles" (a batch's random obstacles).
std::uint64_t fnv1a64(std::string_view bytes);
std::uint64_t splitmix64(std::uint64_t x);
std::uint64_t streamSeed(std::uint64_t run_seed, std::string_view stream_name);

}  // namespace uavsim::sim
