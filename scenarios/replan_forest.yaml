# yaml-language-server: $schema=../docs/uavsim.schema.json
# Re-planning in a forest corridor: the first plan runs straight along the corridor, through
# six trees it does not know of; a 64 x 16 beam lidar at 10 Hz maps them in flight and the
# planner plans around each as it appears (docs/replanning.md).
scenario:
  name: replan_forest
  world: ../worlds/forest_corridor.yaml
  mission: {type: goto, start: [5, 20, 6], goal: [95, 20, 6]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.0}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller: {reactive: false}  # the re-planner, not the reactive layer, goes around it
  disturbances:
    sensors:
      range: {type: lidar, horizontal_beams: 64, vertical_beams: 16, rate_hz: 10,
              max_range: 30}
  replanning: {enabled: true, rate_hz: 5, horizon_s: 4}
  sim: {max_time: 90, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
