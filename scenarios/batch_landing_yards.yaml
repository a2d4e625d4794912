# yaml-language-server: $schema=../docs/uavsim.schema.json
# The landing Monte Carlo: 200 landings with the default controller, each in one of the 20
# walled yards of worlds/landing_yards/ (tools/generate_landing_yards.py: pads at random
# places, their tops 0 to 2 m up), with 5 mm position fixes at 100 Hz fused by the EKF, in a
# mean wind of 0 to 3 m/s from any direction (the same at every height) with light turbulence.
# docs/control.md has the figures; scenarios/batch_landing_yards_calm.yaml is the calm case.
scenario:
  name: batch_landing_yards
  world: ../worlds/landing_yards/yard_00.yaml
  mission: {type: land, start: [3, 3, 6], pad: pad}
  controller: {estimator: ekf}  # the EKF fuses the 5 mm fixes; without it the truth is fed back
  disturbances:
    wind: {mean: [0, 0, 0], shear_exponent: 0, turbulence: light}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}
      imu: {gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001, accel_bias_walk: 0.001}
  sim: {max_time: 120}
  monte_carlo:
    runs: 200
    seed: 2029
    variations:
      - path: world
        choice:
          [../worlds/landing_yards/yard_00.yaml, ../worlds/landing_yards/yard_01.yaml,
          ../worlds/landing_yards/yard_02.yaml, ../worlds/landing_yards/yard_03.yaml,
          ../worlds/landing_yards/yard_04.yaml, ../worlds/landing_yards/yard_05.yaml,
          ../worlds/landing_yards/yard_06.yaml, ../worlds/landing_yards/yard_07.yaml,
          ../worlds/landing_yards/yard_08.yaml, ../worlds/landing_yards/yard_09.yaml,
          ../worlds/landing_yards/yard_10.yaml, ../worlds/landing_yards/yard_11.yaml,
          ../worlds/landing_yards/yard_12.yaml, ../worlds/landing_yards/yard_13.yaml,
          ../worlds/landing_yards/yard_14.yaml, ../worlds/landing_yards/yard_15.yaml,
          ../worlds/landing_yards/yard_16.yaml, ../worlds/landing_yards/yard_17.yaml,
          ../worlds/landing_yards/yard_18.yaml, ../worlds/landing_yards/yard_19.yaml]
      - {path: disturbances.wind.mean.0, uniform: [-2.1213, 2.1213]}
      - {path: disturbances.wind.mean.1, uniform: [-2.1213, 2.1213]}
