# A pass along one span of the Swissgrid 220 kV line (towers 141 to 142 of way 1016, 260 m) in
# worlds/vaduz_220kv.yaml, imported from OpenStreetMap (data (c) OpenStreetMap contributors,
# ODbL 1.0): 5 m beside its outer phase and 2 m above it, with the default lidar and re-planning.
scenario:
  name: vaduz_220kv_inspection
  world: ../worlds/vaduz_220kv.yaml
  mission: {type: inspect_line, start: [-350, 150, 12], line: line_w1016_s141_p1, standoff: 5.0,
            height_offset: 2.0}
  planner: {type: astar, resolution: 2.5, safety_radius: 1.5}
  trajectory: {max_speed: 3.0, max_accel: 1.5}
  disturbances:
    sensors:
      range: {type: lidar}
  replanning: {enabled: true}
  sim: {max_time: 300, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
