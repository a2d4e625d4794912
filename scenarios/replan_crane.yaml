# yaml-language-server: $schema=../docs/uavsim.schema.json
# Across the line corridor as scenarios/corridor_goto.yaml flies it, with a crane under the span
# that the first plan does not know of: its boom lies across the planned path at the path's
# height. The lidar maps it in flight and the planner plans around it (docs/replanning.md).
scenario:
  name: replan_crane
  world: ../worlds/line_corridor_crane.yaml
  mission: {type: goto, start: [10, 20, 27], goal: [90, 80, 27]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.5}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller: {reactive: false}  # the re-planner, not the reactive layer, goes around it
  disturbances:
    wind: {mean: [0, 1.5, 0]}
    sensors:
      range: {type: lidar, horizontal_beams: 90, vertical_beams: 16, rate_hz: 10,
              max_range: 40}
  replanning: {enabled: true, rate_hz: 5, horizon_s: 4}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
