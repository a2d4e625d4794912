# yaml-language-server: $schema=../docs/uavsim.schema.json
# Re-planning through a forest of real tree meshes (worlds/forest_meshes.yaml): the first plan
# runs straight along the forest's axis through seven objects it does not know of (four mesh
# trees, a shed, a truck, a pole). The default lidar (a VLP-16's 16 rings, thinned to 180 columns,
# 100 m, 10 Hz) maps them in flight and the planner plans around each as it appears
# (docs/replanning.md). `--set disturbances.sensors.range.preset=vlp16` gives the lidar's real
# 1800 columns (docs/mapping.md gives the cost of each).
scenario:
  name: replan_forest_meshes
  world: ../worlds/forest_meshes.yaml
  mission: {type: goto, start: [4, 25, 5], goal: [116, 25, 5]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.0}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller: {reactive: false}
  disturbances:
    sensors:
      range: {type: lidar}
  replanning: {enabled: true, rate_hz: 5, horizon_s: 4}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
