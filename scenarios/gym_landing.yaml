# yaml-language-server: $schema=../docs/uavsim.schema.json
# Task uavsim/Landing-v0 of the gymnasium environments (uavsim.gym, docs/python.md): touch down
# on a 1 m pad, at most 0.5 m/s, from a random point 4 to 10 m up and up to 6 m beside it, in a
# light random wind. Under a caller's controller the landing's descent phase begins at once:
# the first contact with the pad (or the ground) is the touchdown; the flight ends 1 s later.
scenario:
  name: gym_landing
  world: ../worlds/landing_field.yaml
  mission: {type: land, start: [20, 20, 6], pad: pad}
  planner: {type: straight}
  disturbances:
    wind: {mean: [0, 0, 0], turbulence: light}
  sim: {max_time: 40}
  success: {max_touchdown_speed: 0.5}
  monte_carlo:
    runs: 100
    seed: 37
    variations:
      - {path: mission.start.0, uniform: [14, 26]}
      - {path: mission.start.1, uniform: [14, 26]}
      - {path: mission.start.2, uniform: [4, 10]}
      - {path: disturbances.wind.mean.0, uniform: [-2, 2]}
      - {path: disturbances.wind.mean.1, uniform: [-2, 2]}
