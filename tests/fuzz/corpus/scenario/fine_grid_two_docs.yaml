scenario:
  name: s
  world: ../worlds/open_field.yaml
  mission: {type: goto, start: [10, 20, 10], goal: [90, 80, 10]}
  planner: {resolution: 0.1}
---
scenario: {}
