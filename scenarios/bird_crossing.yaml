# yaml-language-server: $schema=../docs/uavsim.schema.json
# The reactive layer's test case: a straight 40 m flight across an open field while a 0.3 m
# bird crosses the path at 3 m/s, timed to meet the vehicle at (25, 20, 10) (it starts about
# 5 s before the undisturbed flight passes x = 25; docs/dynamic_obstacles.md has the times). `--set
# controller.reactive=false` flies into it.
scenario:
  name: bird_crossing
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [5, 20, 10], goal: [45, 20, 10]}
  planner: {type: straight}
  disturbances:
    dynamic_obstacles:
      - {name: bird_1, sphere: {radius: 0.3}, waypoints: [[25, 5, 10], [25, 38, 10]], speed: 3.0, start: 2.64}
  sim: {max_time: 40}
