#include "sim/base/random_streams.h"

#include <gtest/gtest.h>

namespace uavsim::sim {
namespace {

TEST(RandomStreams, KnownValues) {
  // FNV-1a reference values (the empty string is the offset basis; "a" from the spec).
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  // SplitMix64 seeded with 0: the first output of the reference generator.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

TEST(RandomStreams, StreamsDifferByNameAndSeed) {
  EXPECT_NE(streamSeed(1, "wind"), streamSeed(1, "gps"));
  EXPECT_NE(streamSeed(1, "wind"), streamSeed(2, "wind"));
  EXPECT_EQ(streamSeed(7, "planner"), streamSeed(7, "planner"));
}

}  // namespace
}  // namespace uavsim::sim
