# yaml-language-server: $schema=../docs/uavsim.schema.json
# Through a forest beside a power line in gusty wind: from the line's western pole to the far
# side of the forest, 5 m up between the trunks and crowns, with the default planner,
# trajectory and controller; a 3 m/s mean wind across the line, light turbulence and three
# strong gusts.
scenario:
  name: forest_line_goto
  world: ../worlds/forest_line.yaml
  mission: {type: goto, start: [4, 14, 5], goal: [114, 40, 5]}
  trajectory: {max_speed: 4.0}
  disturbances:
    wind:
      mean: [0, 3, 0]
      turbulence: light
      gusts:
        - {start: 8, duration: 3, amplitude: [4, 3, 0]}
        - {start: 20, duration: 2, amplitude: [-3, 5, 1]}
        - {start: 31, duration: 4, amplitude: [5, -2, 0]}
  sim: {max_time: 120, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
