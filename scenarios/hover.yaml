# yaml-language-server: $schema=../docs/uavsim.schema.json
# Hold a point at 10 m for 20 s in still air (planner straight with start = goal).
scenario:
  name: hover
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [50, 50, 10], goal: [50, 50, 10]}
  planner: {type: straight}
  success: {goal_tolerance: 0.02, settle_time: 20}
  sim: {max_time: 25}
