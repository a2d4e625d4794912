# yaml-language-server: $schema=../docs/uavsim.schema.json
# The inspection study's experiment (inspection_astar_pid.txt, "simulation experiments",
# Tables 1 to 4), as one Monte Carlo batch of 10 runs; tools/reproduce_papers.sh flies it
# with each controller of Table 4 and writes docs/paper_results.md.
# - Area: the study's 100 m cube with trees, buildings, hills and the 50 m line at 10 m
#   (worlds/inspection_area.yaml), plus 12 trees planted anew in every run (monte_carlo.
#   obstacles): each run has its own obstacle configuration, the same for every controller
#   (the field is drawn from the run's seed, which does not depend on the controller).
# - Mission (Table 1): A* on a 1 m grid from (0, 0, 10) to (100, 100, 10).
# - Vehicle (Table 3): the f450 preset, 2.5 kg, 4 x 15 N = 60 N of thrust, with the study's
#   5200 mAh pack (4S; the other battery values are the f450 pack's, docs/vehicle.md).
# - Controller: Table 2's gains (`paper_pid`); the script also flies `cascade` (uavsim's
#   default), `mpc` and the camera-based sensing preset (`--set` overrides of this file).
# - Sensing: GPS and IMU fused by the EKF. The study gives no noise levels; chosen:
#   an RTK GNSS receiver as inspection drones carry (2 cm at 10 Hz, 50 ms latency, a bias
#   walk of 2 mm/sqrt(s)) and a consumer MEMS IMU at 500 Hz (the landing scenario's values).
# - Wind: the study names gusts without a strength; chosen: a 2 m/s breeze from the west
#   (Beaufort 2 at 10 m) and three 1-cosine gusts of 4 to 4.2 m/s peak along, across and
#   against the track (a gust factor of about 2, typical near the ground), at the same times
#   in every run. No Dryden turbulence: the study names gusts only, and light turbulence
#   alone triples to quadruples every controller's error (docs/paper_results.md, measured).
# - Obstacle count: the study gives none; 12 random trees (meshes/tree.obj scaled 1.3: 11 m
#   tall, above the 10 m flight level) on top of the world's 8 trees, 4 buildings, 2 hills.
scenario:
  name: paper_inspection_astar_pid
  world: ../worlds/inspection_area.yaml
  vehicle:
    preset: f450
    battery: {capacity_mah: 5200}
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
  controller: {preset: paper_pid, estimator: ekf}  # Table 2's; tools/reproduce_papers.py flies each preset
  disturbances:
    wind:
      mean: [2, 0, 0]
      gusts:
        - {start: 10, duration: 2, amplitude: [4, 0, 0]}
        - {start: 25, duration: 3, amplitude: [0, 4, 0]}
        - {start: 40, duration: 2, amplitude: [-3, 3, 0]}
    sensors:
      gps: {sigma: 0.02, rate_hz: 10, latency: 0.05, bias_walk: 0.002}
      imu: {rate_hz: 500, gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001,
            accel_bias_walk: 0.001}
  sim: {physics_hz: 1000, control_hz: 500, max_time: 180, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
  monte_carlo:
    runs: 10
    seed: 2024
    obstacles:
      count: 12
      class: tree
      mesh: ../meshes/tree.obj
      scale: [1.3, 1.3, 1.3]
      region: {min: [5, 5, 0], max: [95, 95, 0]}
      yaw_deg: [0, 360]
      min_spacing: 8
      keep_clear: 6
