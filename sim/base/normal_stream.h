#pragma once

#include <cstdint>
#include <random>

namespace uavsim::sim {

// Standard normal deviates from a seeded 64-bit Mersenne Twister, by the Box-Muller
// transform on 53-bit uniforms. Written out rather than std::normal_distribution, whose
// algorithm the standard leaves to the library: the same seed must give the same
// numbers on every platform.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : engine_(seed) {}

  // A uniform double in (0, 1): 53 random bits, never 0.
  double uniform() {
    return (static_cast<double>(engine_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }

  double next();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace uavsim::sim
