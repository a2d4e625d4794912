# yaml-language-server: $schema=../docs/uavsim.schema.json
# A forest corridor 100 m long and 40 m wide: two known rows of trees along its sides and,
# across its axis, trees the planner's prior map does not hold (`known: false`) that only a
# range sensor finds in flight (scenarios/replan_forest.yaml).
world:
  name: forest_corridor
  bounds: {min: [0, 0, 0], max: [100, 40, 20]}
  ground: {height: 0.0}
  objects:
    - {name: row_s_1, class: tree, cylinder: {radius: 0.4, height: 14}, position: [15, 8, 7]}
    - {name: row_s_2, class: tree, cylinder: {radius: 0.4, height: 14}, position: [30, 9, 7]}
    - {name: row_s_3, class: tree, cylinder: {radius: 0.4, height: 14}, position: [45, 8, 7]}
    - {name: row_s_4, class: tree, cylinder: {radius: 0.4, height: 14}, position: [60, 9, 7]}
    - {name: row_s_5, class: tree, cylinder: {radius: 0.4, height: 14}, position: [75, 8, 7]}
    - {name: row_s_6, class: tree, cylinder: {radius: 0.4, height: 14}, position: [90, 9, 7]}
    - {name: row_n_1, class: tree, cylinder: {radius: 0.4, height: 14}, position: [20, 32, 7]}
    - {name: row_n_2, class: tree, cylinder: {radius: 0.4, height: 14}, position: [35, 31, 7]}
    - {name: row_n_3, class: tree, cylinder: {radius: 0.4, height: 14}, position: [50, 32, 7]}
    - {name: row_n_4, class: tree, cylinder: {radius: 0.4, height: 14}, position: [65, 31, 7]}
    - {name: row_n_5, class: tree, cylinder: {radius: 0.4, height: 14}, position: [80, 32, 7]}
    - {name: oak, class: tree, mesh: ../meshes/tree.obj, position: [50, 14, 0]}
    # Across the first plan: unknown.
    - {name: unknown_1, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [32, 20, 8]}
    - {name: unknown_2, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [34, 16.5, 8]}
    - {name: unknown_3, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [34, 23.5, 8]}
    - {name: unknown_4, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [62, 21, 8]}
    - {name: unknown_5, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [64, 25, 8]}
    - {name: unknown_6, class: tree, known: false, cylinder: {radius: 0.5, height: 16},
       position: [78, 18, 8]}
