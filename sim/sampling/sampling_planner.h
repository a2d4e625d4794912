#pragma once

#include <memory>

#include "planning/planner.h"
#include "planning/planner_factory.h"
#include "sim/clearance/clearance_monitor.h"
#include "sim/scenario/scenario.h"

namespace uavsim::sim {

// The OMPL planners (RRT*, Informed RRT*, BIT*, PRM*, RRT-Connect) behind planning::Planner,
// planning in continuous R^3 within the world's bounds against its exact geometry: a state is
// valid when a sphere of radius inflation_m (safety radius plus vehicle radius) centred on it
// clears every object, line, pad and the ground (ExactMotionChecker), and so is a motion at
// every point. They ignore the problem's grid and plan from start_W to goal_W.
//
// Reproducibility: OMPL seeds every random generator it creates from one process-wide
// sequence (ompl::RNG::setSeed). solve() restarts that sequence from the problem's seed and
// holds a process-wide lock while it builds and runs the planner, so a seed gives the same path
// whatever ran before and on whichever thread; sampling plans of one process run one at a time.
// The search must also end on its iteration budget (SamplingOptions::iterations), not on
// its time limit.
//
// PlannerResult: path_W is OMPL's solution path (not shortcut), length_m its length, cost_m
// the objective's cost; nodes_expanded the states in the planner's graph; iterations the
// search iterations run; cost_progress each improvement of the best cost (RRT*, Informed RRT*,
// BIT*), first_solution_ms when the first path was found (those and RRT-Connect). A start
// within 1e-9 m of the goal (and valid) is the trivial path [start_W, goal_W], found without
// running OMPL (nodes_expanded and iterations 0), as A* finds its one cell.
// Throws std::invalid_argument for a type that is not in kSamplingPlanners.
std::unique_ptr<planning::Planner> makeSamplingPlanner(planning::PlannerType type,
                                                       const SamplingOptions& options,
                                                       const ClearanceMonitor::Geometry& geometry,
                                                       const Bounds& bounds, double inflation_m);

}  // namespace uavsim::sim
