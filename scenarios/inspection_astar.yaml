# yaml-language-server: $schema=../docs/uavsim.schema.json
# The inspection study's mission (inspection_astar_pid.txt): A* on a 1 m grid from
# (0, 0, 10) to (100, 100, 10) across the inspection area, a line at 10 m on the way,
# tracked by the cascaded PID under a steady wind with a gust.
scenario:
  name: inspection_astar
  world: ../worlds/inspection_area.yaml
  vehicle: {preset: f450}
  mission:
    type: goto
    start: [0, 0, 10]
    goal: [100, 100, 10]
  planner:
    type: astar
    resolution: 1.0
    safety_radius: 1.0
    astar: {connectivity: 26, heuristic: octile}
  trajectory: {smoothing: bspline, max_speed: 3.0, max_accel: 2.0}
  disturbances:
    wind: {mean: [2, 0, 0], gusts: [{start: 10, duration: 2, amplitude: [5, 0, 0]}]}
  sim: {physics_hz: 1000, control_hz: 500, max_time: 180, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
