#include "sim/report/shell_quote.h"

#include <gtest/gtest.h>

namespace uavsim::sim {
namespace {

TEST(ShellQuote, LeavesSafeWordsAndQuotesTheRest) {
  EXPECT_EQ(shellQuote("scenarios/landing_apf_aco.yaml"), "scenarios/landing_apf_aco.yaml");
  EXPECT_EQ(shellQuote("planner.type=apf_aco"), "planner.type=apf_aco");
  EXPECT_EQ(shellQuote("my scenario.yaml"), "'my scenario.yaml'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
  EXPECT_EQ(shellQuote(""), "''");
}

}  // namespace
}  // namespace uavsim::sim
