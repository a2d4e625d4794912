// The one table of planner types (sim/scenario/planner_types.h): every type has one row, the
// names are distinct, the factory a row names builds the planner under the row's name, and the
// key table's choices are the table's names.
#include "sim/scenario/planner_types.h"

#include <set>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "planning/planner_factory.h"
#include "sim/scenario/key_tables.h"

namespace uavsim::sim {
namespace {

using planning::PlannerFactory;
using planning::PlannerType;

TEST(PlannerTypes, EveryTypeHasOneRowInTheOrderOfTheEnum) {
  ASSERT_EQ(kPlanners.size(), static_cast<std::size_t>(PlannerType::kRrtConnect) + 1);
  std::set<std::string> names;
  for (std::size_t i = 0; i < kPlanners.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(kPlanners[i].type), i) << kPlanners[i].name;
    EXPECT_TRUE(names.insert(std::string(kPlanners[i].name)).second) << kPlanners[i].name;
    EXPECT_EQ(&plannerInfo(kPlanners[i].type), &kPlanners[i]);
    EXPECT_EQ(kPlannerTypeNames[i].first, kPlanners[i].name);
    EXPECT_EQ(kPlannerTypeNames[i].second, kPlanners[i].type);
  }
}

TEST(PlannerTypes, PlanningBuildsItsRowsUnderTheirNamesAndRefusesTheOthers) {
  for (const planning::PlannerInfo& p : kPlanners) {
    SCOPED_TRACE(std::string(p.name));
    if (p.factory == PlannerFactory::kPlanning) {
      const auto planner = planning::makePlanner(p.type);
      EXPECT_EQ(planner->name(), p.name);
      EXPECT_EQ(planner->needsGrid(), p.needs_grid);
      EXPECT_NE(p.kind, planning::PlannerKind::kSampling);
    } else {
      EXPECT_THROW(planning::makePlanner(p.type), std::invalid_argument);
      EXPECT_EQ(p.kind, planning::PlannerKind::kSampling);
      EXPECT_TRUE(isSamplingPlanner(p.type));
    }
  }
}

TEST(PlannerTypes, TheKeyTableOffersTheTableNames) {
  std::string joined;
  for (const planning::PlannerInfo& p : kPlanners) {
    joined += (joined.empty() ? "" : " | ") + std::string(p.name);
  }
  const KeySection* planner = findKeySection("scenario.planner");
  ASSERT_NE(planner, nullptr);
  bool found = false;
  for (const KeySpec& key : planner->keys) {
    if (key.name != "type") continue;
    EXPECT_EQ(key.limits, joined);
    found = true;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace uavsim::sim
