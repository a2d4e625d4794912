# yaml-language-server: $schema=../docs/uavsim.schema.json
# The inspection of circuit line_w1016 as sorties from a take-off point beside each tower (docs/osm.md, "The inspection
# scenario"). Data (c) OpenStreetMap contributors, ODbL 1.0.
# Made by uavsim import-osm ../shared/external/osm/liechtenstein-2013-08-03.osm.pbf --along 1016 --buffer 150 --from-tower 137 --to-tower 146 --out worlds/vaduz_220kv.yaml --scenario scenarios/vaduz_220kv_inspection.yaml
scenario:
  name: vaduz_220kv_inspection
  world: ../worlds/vaduz_220kv.yaml
  mission:
    type: inspect_line
    start: [398.1, 1396.9, 3.0]
    circuit: line_w1016
    from_tower: tower_n59739
    to_tower: tower_n23327
    standoff: 5.0
    height_offset: 2.0
    reserve_pct: 20
    takeoff_points:
      - [398.1, 1396.9, 3.0]
      - [138.9, 1152.8, 3.0]
      - [-32.5, 789.5, 3.0]
      - [-190.6, 455.4, 3.0]
      - [-347.6, 140.6, 3.0]
      - [-235.5, -84.4, 3.0]
      - [-83.6, -413.9, 3.0]
      - [83.2, -791.2, 3.0]
      - [-25.5, -1092.7, 3.0]
      - [-80.4, -1413.6, 3.0]
  planner: {type: astar, resolution: 2.5, safety_radius: 1.5}
  trajectory: {max_speed: 3.0, max_accel: 1.5}
  disturbances:
    sensors:
      range: {type: lidar}
  replanning: {enabled: true}
  sim: {max_time: 780, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
