# yaml-language-server: $schema=../docs/uavsim.schema.json
# A tower inspection: stacked orbits round the line corridor's tower_a (the project's lattice
# tower, with the three-phase line and the earth wires attached), from a take-off point
# south-west of it and back, with the default camera (the 20 MP zoom, 30.54 deg) and the default
# standoff, which follows from the camera and the inspection's criteria: 6.17 m outside the
# tower's section, from where a member's top or underside as far inside the section is resolved
# at 3 mm at 60 deg incidence. The levels and the speed follow from the camera's footprint at the
# standoff (docs/inspection.md, "Inspecting a tower"); the gimbal turns to the nearest part no
# frame has seen yet that it has in view.
scenario:
  name: tower_inspection
  world: ../worlds/line_corridor.yaml
  vehicle:
    payload:
      camera: {}
  mission: {type: inspect_tower, start: [15, 35, 3], tower: tower_a}
  planner: {type: astar, resolution: 0.5, safety_radius: 1.0}
  trajectory: {max_speed: 2.0, max_accel: 1.5}
  sim: {max_time: 900, seed: 1}
  success: {goal_tolerance: 0.5, min_clearance: 0.5}
