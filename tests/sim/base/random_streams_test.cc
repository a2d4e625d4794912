#include "sim/base/random_streams.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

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

// No two streams of kStreams can give the same seed: streamSeed is splitmix64 (a bijection) of
// the run seed XOR the name's hash, so two names collide exactly when their hashes do; and no
// member of a family can spell another entry's name.
TEST(RandomStreams, NoTwoListedStreamsCollide) {
  std::set<std::uint64_t> hashes;
  std::set<std::uint64_t> seeds;
  for (const StreamName& a : kStreams) {
    EXPECT_TRUE(hashes.insert(fnv1a64(a.name)).second) << a.name;
    for (std::uint64_t run_seed : {0ULL, 1ULL, 42ULL, ~0ULL}) {
      EXPECT_TRUE(seeds.insert(streamSeed(run_seed, a.name)).second) << a.name;
    }
    for (const StreamName& b : kStreams) {
      if (&a == &b) continue;
      if (a.prefix) {
        EXPECT_FALSE(b.name.starts_with(a.name)) << b.name << " in family " << a.name;
      }
    }
  }
  // The legs' families are what the mission planner spells.
  const auto family = [](const std::string& name) {
    for (const StreamName& s : kStreams) {
      if (s.prefix && s.name == name) return true;
    }
    return false;
  };
  EXPECT_TRUE(family(std::string(streams::kPlanner) + std::string(streams::kLegSuffix)));
  EXPECT_TRUE(family(std::string(streams::kReplanner) + std::string(streams::kLegSuffix)));
}

// Every streamSeed(...) of the simulator and the program draws from a stream of kStreams: its
// name is one of the streams:: constants (alone, or a family's prefix followed by what the run
// names), never a literal of its own. The exceptions are listed: the mission planner's leg
// streams are its PlanStart::stream (a streams:: constant) and a leg suffix; the bootstrap of
// `uavsim compare` draws from its own seed, not a run's.
TEST(RandomStreams, EveryUserNamesAListedStream) {
  namespace fs = std::filesystem;
  const std::set<std::string> listed_constants = [] {
    std::ifstream in(fs::path(UAVSIM_SOURCE_DIR) / "sim/base/random_streams.h");
    std::stringstream text;
    text << in.rdbuf();
    std::set<std::string> out;
    const std::string all = text.str();
    const std::regex constant(R"(constexpr std::string_view (k\w+) = )");
    for (std::sregex_iterator it(all.begin(), all.end(), constant), end; it != end; ++it) {
      out.insert("streams::" + (*it)[1].str());
    }
    return out;
  }();
  ASSERT_GE(listed_constants.size(), std::size(kStreams) - 2);
  const std::set<std::string> exceptions = {"start.stream", "std::string(start.stream)",
                                            "metrics[m].name"};
  // The second argument of every call, up to its first operator or closing bracket.
  const std::regex call(R"(streamSeed\(([^,;]*),\s*([^;]*?)(\)\s*[,;)]|\s\+))");
  int calls = 0;
  for (const char* room : {"sim", "apps"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(UAVSIM_SOURCE_DIR) / room)) {
      const fs::path& p = entry.path();
      if (p.extension() != ".cc" && p.extension() != ".h") continue;
      if (p.parent_path().filename() == "base") continue;  // the definition
      std::ifstream in(p);
      std::stringstream text;
      text << in.rdbuf();
      std::string all = text.str();
      all = std::regex_replace(all, std::regex(R"(//[^\n]*)"), "");  // comments name streams too
      for (std::sregex_iterator it(all.begin(), all.end(), call), end; it != end; ++it) {
        ++calls;
        std::string name = std::regex_replace((*it)[2].str(), std::regex(R"(\s+)"), "");
        if (exceptions.count(name) != 0) continue;
        const std::smatch::size_type open = name.find("std::string(");
        if (open == 0) name = name.substr(12, name.find(')') - 12);
        EXPECT_EQ(listed_constants.count(name), 1u) << p << ": streamSeed(..., " << name;
      }
    }
  }
  EXPECT_GE(calls, 11);  // the users listed in kStreams, found
}

}  // namespace
}  // namespace uavsim::sim
