# yaml-language-server: $schema=../docs/uavsim.schema.json
# The approach to the landing site: into the U of walls to 2 m above the pad, the
# concave obstacle between start and goal, as a goto (the whole landing, mission type
# land, is scenarios/landing_apf_aco.yaml).
scenario:
  name: landing_approach
  world: ../worlds/landing_site.yaml
  mission: {type: goto, start: [36, 20, 5], goal: [22, 20, 2.0]}
  planner: {type: astar, resolution: 0.5, safety_radius: 0.5}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  sim: {max_time: 90, seed: 1}
  success: {goal_tolerance: 0.1, min_clearance: 0.3}
