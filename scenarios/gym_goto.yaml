# yaml-language-server: $schema=../docs/uavsim.schema.json
# Task uavsim/Goto-v0 of the gymnasium environments (uavsim.gym, docs/python.md): track the
# planned reference from a random start to a random goal, 1 to 57 m apart, over open ground in
# a light random wind. Every reset draws a run of the monte_carlo block; `uavsim batch` flies
# the same distribution with the built-in cascade, the baseline to beat.
scenario:
  name: gym_goto
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [40, 40, 10], goal: [60, 60, 10]}
  planner: {type: straight}
  trajectory: {max_speed: 4.0, max_accel: 2.0}
  disturbances:
    wind: {mean: [0, 0, 0], turbulence: light}
  sim: {max_time: 30}
  success: {goal_tolerance: 0.3, settle_time: 1}
  monte_carlo:
    runs: 100
    seed: 37
    variations:
      - {path: mission.start.0, uniform: [30, 70]}
      - {path: mission.start.1, uniform: [30, 70]}
      - {path: mission.start.2, uniform: [5, 15]}
      - {path: mission.goal.0, uniform: [30, 70]}
      - {path: mission.goal.1, uniform: [30, 70]}
      - {path: mission.goal.2, uniform: [5, 15]}
      - {path: disturbances.wind.mean.0, uniform: [-2, 2]}
      - {path: disturbances.wind.mean.1, uniform: [-2, 2]}
