# yaml-language-server: $schema=../docs/uavsim.schema.json
# The landing study's mission: from outside the landing site, into the U of walls and
# down onto pad_a, planned by the potential-field ant colony. Mocap-grade sensing (5 mm
# at 100 Hz, fused with the IMU by the EKF) and light wind with light turbulence.
scenario:
  name: landing_apf_aco
  world: ../worlds/landing_site.yaml
  mission: {type: land, start: [36, 20, 5], pad: pad_a, approach_height: 3.0, descent_speed: 0.25}
  planner: {type: apf_aco, resolution: 0.5, safety_radius: 0.5}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  # A precision-landing tuning of the cascade (docs/control.md): a stiffer position loop,
  # stiffest along z, where thrust acts without the attitude loop in between. Retuned for the
  # rotor aerodynamics (docs/vehicle.md): the wind's force is 2 to 8 times the body drag's, so
  # the horizontal integral needs room for 3 m/s^2 and the loops more stiffness against gusts.
  # (Before: kp [16, 16, 30], kd [8, 8, 12], ki [6, 6, 20], integral_limit [1, 1, 2],
  # attitude kp [14, 14, 4].)
  # `tools/tune_landing.sh` derives this block's position and attitude gains anew from the
  # preset's with uavsim tune (20 runs a candidate, 60 candidates; its time, its gains and what
  # they do on fresh seeds: docs/tune.md).
  controller:
    preset: cascade
    estimator: ekf
    position: {kp: [36, 36, 90], kd: [12, 12, 22], ki: [20, 20, 70], integral_limit: [3, 3, 2]}
    attitude: {kp: [24, 24, 4]}
  disturbances:
    wind: {mean: [1.0, 0.5, 0], reference_height: 10, turbulence: light}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}  # motion capture
      imu: {rate_hz: 500, gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001,
            accel_bias_walk: 0.001}
  sim: {max_time: 120, seed: 1}
  success: {min_clearance: 0.3, max_touchdown_speed: 0.5}
