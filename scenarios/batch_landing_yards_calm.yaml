# yaml-language-server: $schema=../docs/uavsim.schema.json
# The landing Monte Carlo in calm air: as scenarios/batch_landing_yards.yaml (20 walled yards,
# pads at random places and heights, 5 mm sensing) with no wind and no turbulence.
scenario:
  name: batch_landing_yards_calm
  world: ../worlds/landing_yards/yard_00.yaml
  mission: {type: land, start: [3, 3, 6], pad: pad}
  controller: {estimator: ekf}  # the EKF fuses the 5 mm fixes; without it the truth is fed back
  disturbances:
    wind: {mean: [0, 0, 0]}
    sensors:
      gps: {sigma: 0.005, rate_hz: 100}
      imu: {gyro_noise: 0.003, accel_noise: 0.05, gyro_bias_walk: 0.0001, accel_bias_walk: 0.001}
  sim: {max_time: 120}
  monte_carlo:
    runs: 200
    seed: 2030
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
