# yaml-language-server: $schema=../docs/uavsim.schema.json
# A patrol round the walled pen of the walled yard, lap after lap until the battery (a small
# 1500 mAh 4S pack) falls to the 30 % reserve; then the vehicle breaks off, flies back to the
# start on a plan made there and then, and hovers.
scenario:
  name: patrol_walled_yard
  world: ../worlds/walled_yard.yaml
  vehicle: {preset: f450, battery: {capacity_mah: 1500}}
  mission:
    type: patrol
    start: [6, 6, 2]
    repeat: until_reserve
    return_home_pct: 30
    waypoints:
      - {p: [20, 33, 2]}
      - {p: [33, 20, 2], dwell_s: 2}
      - {p: [20, 7, 2]}
  planner: {type: astar, resolution: 0.5, safety_radius: 0.6}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  sim: {max_time: 600, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.3}
