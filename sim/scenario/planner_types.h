#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "planning/planner_table.h"

namespace uavsim::sim {

// The one table of planner types: planning/'s own (planning::kPlanningPlanners) and OMPL's,
// joined. The loader validates planner.type against it, `uavsim run --help` and `uavsim keys`
// (so docs/format.md and the schema) list it, the Python module names a scenario's planner from
// it, and sim/mission/ builds a planner by its factory column. A new planner is a row here (or in
// planning/'s table) and a case in its factory.
//
// The OMPL rows live here, not in sim/sampling/, because the loader (this room) must read them and
// may not include sim/sampling/, which comes after it in the room order (tools/check_rooms.py);
// sim/sampling/ builds them (makeSamplingPlanner).
inline constexpr planning::PlannerInfo kSamplingPlanners[] = {
    {"rrt_star", planning::PlannerType::kRrtStar, planning::PlannerKind::kSampling, false, false,
     planning::PlannerFactory::kSampling},
    {"informed_rrt_star", planning::PlannerType::kInformedRrtStar, planning::PlannerKind::kSampling,
     false, false, planning::PlannerFactory::kSampling},
    {"bit_star", planning::PlannerType::kBitStar, planning::PlannerKind::kSampling, false, false,
     planning::PlannerFactory::kSampling},
    {"prm_star", planning::PlannerType::kPrmStar, planning::PlannerKind::kSampling, false, false,
     planning::PlannerFactory::kSampling},
    {"rrt_connect", planning::PlannerType::kRrtConnect, planning::PlannerKind::kSampling, false,
     false, planning::PlannerFactory::kSampling},
};

// Every planner type a scenario may name, planning/'s first, in the order of
// planning::PlannerType.
inline constexpr auto kPlanners = [] {
  std::array<planning::PlannerInfo,
             std::size(planning::kPlanningPlanners) + std::size(kSamplingPlanners)>
      out{};
  std::copy(std::begin(planning::kPlanningPlanners), std::end(planning::kPlanningPlanners),
            out.begin());
  std::copy(std::begin(kSamplingPlanners), std::end(kSamplingPlanners),
            out.begin() + std::size(planning::kPlanningPlanners));
  return out;
}();

// planner.type's names, as the contract spells them (the loader's choice).
inline constexpr auto kPlannerTypeNames = [] {
  std::array<std::pair<std::string_view, planning::PlannerType>, kPlanners.size()> out{};
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {kPlanners[i].name, kPlanners[i].type};
  return out;
}();

// The row of `type`; every PlannerType has one (tests/sim/scenario/planner_types_test.cc).
constexpr const planning::PlannerInfo& plannerInfo(planning::PlannerType type) {
  const planning::PlannerInfo* p = planning::findPlanner(kPlanners, type);
  if (p == nullptr) throw std::invalid_argument("plannerInfo: a planner type without a row");
  return *p;
}

constexpr bool isSamplingPlanner(planning::PlannerType type) {
  return plannerInfo(type).kind == planning::PlannerKind::kSampling;
}

}  // namespace uavsim::sim
