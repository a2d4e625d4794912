# yaml-language-server: $schema=../docs/uavsim.schema.json
# corridor_goto with traffic: a bird crossing the planned path at 4 m/s, timed to meet the
# vehicle mid-span, a second bird on a random walk north-east of the line, and a truck
# driving a loop on the service road. RTK-grade GPS fused with the IMU by the EKF; the
# reactive layer (controller.reactive) sees the birds through the obstacle sensor.
# `--set controller.reactive=false` shows what the crossing bird does without it.
scenario:
  name: corridor_birds
  world: ../worlds/line_corridor.yaml
  mission: {type: goto, start: [10, 20, 27], goal: [90, 80, 27]}
  planner: {type: astar, resolution: 1.0, safety_radius: 1.5}
  trajectory: {max_speed: 3.0, max_accel: 2.0}
  controller:  # the EKF fuses the RTK fixes; the reactive layer is what this scenario shows
    estimator: ekf
    reactive: true
    avoidance: {safety_radius: 2.0, horizon: 2.0}
  disturbances:
    wind: {mean: [0, 1.5, 0]}
    sensors:
      gps: {sigma: 0.02, rate_hz: 10, latency: 0.05}
      imu: {rate_hz: 500, gyro_noise: 0.003, accel_noise: 0.05}
      obstacles: {range: 15, sigma: 0.05, rate_hz: 20}
    dynamic_obstacles:
      - {name: bird_crossing, sphere: {radius: 0.3}, speed: 4.0, start: 13.3,
         waypoints: [[32.9, 70.5, 27.3], [61.1, 42.3, 27.3]]}
      - {name: bird_wandering, sphere: {radius: 0.25}, speed: 3.0,
         waypoints: [[75, 75, 32]], random_walk: {region: {min: [60, 60, 22], max: [95, 95, 40]}}}
      - {name: truck, box: {size: [5, 2.2, 2.5]}, speed: 5.0, loop: true,
         waypoints: [[5, 22, 1.25], [95, 22, 1.25], [95, 26, 1.25], [5, 26, 1.25]]}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
