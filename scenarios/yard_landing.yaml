# yaml-language-server: $schema=../docs/uavsim.schema.json
# A landing written as a new user would: from outside the walled yard onto its pad with the
# default planner, trajectory and controller, a motion-capture-grade position fix (5 mm at
# 100 Hz) fused by the EKF, in a breeze with light turbulence.
scenario:
  name: yard_landing
  world: ../worlds/walled_yard.yaml
  mission: {type: land, start: [4, 10, 5], pad: pad}
  controller: {estimator: ekf}  # the EKF fuses the 5 mm fixes; without it the truth is fed back
  disturbances:
    wind: {mean: [2.0, 1.0, 0], turbulence: light}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}
      imu: {gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001, accel_bias_walk: 0.001}
  sim: {max_time: 120, seed: 1}
