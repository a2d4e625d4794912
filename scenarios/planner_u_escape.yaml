# yaml-language-server: $schema=../docs/uavsim.schema.json
# The potential-field trap of the landing study: start inside the landing site's U of walls
# (open to the west, roofed by a canopy at 4 m on its east side), goal behind its closed east
# wall. Every greedy descent runs into that wall; a planner has to climb over the walls or
# leave by the open side. Used by tools/planner_table.py for docs/planner_comparison.md.
scenario:
  name: planner_u_escape
  world: ../worlds/landing_site.yaml
  mission: {type: goto, start: [20, 20, 2.5], goal: [36, 20, 2.5]}
  planner:
    type: apf_aco
    resolution: 0.5
    safety_radius: 0.5
    apf_aco: {ants: 30, iterations: 60, alpha: 1, beta: 3, gamma: 2, rho: 0.4, q: 100, omega: 1,
              repulsion_radius: 1.5, field_heuristic: intent}
  trajectory: {smoothing: bspline, max_speed: 2.0, max_accel: 1.5}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.3, min_clearance: 0.3}
