# yaml-language-server: $schema=../docs/uavsim.schema.json
# Task uavsim/HoverWind-v0 of the gymnasium environments (uavsim.gym, docs/python.md): hold
# (50, 50, 10) for 20 s from a start up to 1 m off it, in a random mean wind of up to 5 m/s
# with moderate turbulence and a random gust. settle_time beyond max_time: an episode never
# ends early by settling; it is truncated at 20 s (or ends at a failure).
scenario:
  name: gym_hover_wind
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [50, 50, 10], goal: [50, 50, 10]}
  planner: {type: straight}
  disturbances:
    wind:
      mean: [0, 0, 0]
      turbulence: moderate
      gusts: [{start: 8, duration: 2, amplitude: [3, 0, 0]}]
  sim: {max_time: 20}
  success: {goal_tolerance: 0.5, settle_time: 30}
  monte_carlo:
    runs: 100
    seed: 37
    variations:
      - {path: mission.start.0, uniform: [49, 51]}
      - {path: mission.start.1, uniform: [49, 51]}
      - {path: mission.start.2, uniform: [9, 11]}
      - {path: disturbances.wind.mean.0, uniform: [-5, 5]}
      - {path: disturbances.wind.mean.1, uniform: [-5, 5]}
      - {path: disturbances.wind.gusts.0.start, uniform: [2, 16]}
      - {path: disturbances.wind.gusts.0.amplitude.0, uniform: [-4, 4]}
      - {path: disturbances.wind.gusts.0.amplitude.1, uniform: [-4, 4]}
