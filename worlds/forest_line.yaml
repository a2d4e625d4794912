# yaml-language-server: $schema=../docs/uavsim.schema.json
# A forest beside a power line: a 22 kV line on wooden poles every 40 m along the forest's
# southern edge (three conductors at 9.5 m), and 42 trees (trunks and crowns) in the 30 m of
# forest north of it. scenarios/forest_line_goto.yaml flies through the trees in gusts.
world:
  name: forest_line
  bounds: {min: [0, 0, 0], max: [120, 50, 25]}
  ground: {height: 0.0}
  objects:
    - {name: pole_1, class: tower, cylinder: {radius: 0.15, height: 10}, position: [10, 10, 5]}
    - {name: pole_2, class: tower, cylinder: {radius: 0.15, height: 10}, position: [50, 10, 5]}
    - {name: pole_3, class: tower, cylinder: {radius: 0.15, height: 10}, position: [90, 10, 5]}
    - {name: tree_1, class: tree, cylinder: {radius: 0.45, height: 14}, position: [43.8, 21.5, 7]}
    - {name: tree_2, class: tree, mesh: ../meshes/tree.obj, position: [20.7, 33.1, 0], scale: 1.1}
    - {name: tree_3, class: tree, cylinder: {radius: 0.45, height: 14}, position: [67.6, 44.3, 7]}
    - {name: tree_4, class: tree, mesh: ../meshes/tree.obj, position: [20.4, 19.7, 0], scale: 1.0}
    - {name: tree_5, class: tree, cylinder: {radius: 0.35, height: 14}, position: [101.2, 35.9, 7]}
    - {name: tree_6, class: tree, cylinder: {radius: 0.55, height: 10}, position: [67.1, 28.9, 5]}
    - {name: tree_7, class: tree, mesh: ../meshes/tree.obj, position: [18.3, 42.8, 0], scale: 1.0}
    - {name: tree_8, class: tree, mesh: ../meshes/tree.obj, position: [52.6, 33.2, 0], scale: 1.0}
    - {name: tree_9, class: tree, cylinder: {radius: 0.45, height: 10}, position: [65.5, 37.5, 5]}
    - {name: tree_10, class: tree, mesh: ../meshes/tree.obj, position: [32.9, 37.4, 0], scale: 1.0}
    - {name: tree_11, class: tree, mesh: ../meshes/tree.obj, position: [85.5, 31.0, 0], scale: 1.0}
    - {name: tree_12, class: tree, mesh: ../meshes/tree.obj, position: [21.5, 26.0, 0], scale: 1.1}
    - {name: tree_13, class: tree, mesh: ../meshes/tree.obj, position: [94.5, 38.9, 0], scale: 1.2}
    - {name: tree_14, class: tree, mesh: ../meshes/tree.obj, position: [70.0, 19.2, 0], scale: 1.1}
    - {name: tree_15, class: tree, mesh: ../meshes/tree.obj, position: [29.2, 27.3, 0], scale: 1.2}
    - {name: tree_16, class: tree, cylinder: {radius: 0.35, height: 12}, position: [52.8, 45.9, 6]}
    - {name: tree_17, class: tree, mesh: ../meshes/tree.obj, position: [94.5, 26.4, 0], scale: 1.1}
    - {name: tree_18, class: tree, mesh: ../meshes/tree.obj, position: [78.5, 36.4, 0], scale: 1.2}
    - {name: tree_19, class: tree, mesh: ../meshes/tree.obj, position: [40.2, 28.6, 0], scale: 1.2}
    - {name: tree_20, class: tree, cylinder: {radius: 0.35, height: 12}, position: [29.5, 20.5, 6]}
    - {name: tree_21, class: tree, mesh: ../meshes/tree.obj, position: [79.0, 46.6, 0], scale: 1.1}
    - {name: tree_22, class: tree, cylinder: {radius: 0.35, height: 12}, position: [102.1, 21.5, 6]}
    - {name: tree_23, class: tree, mesh: ../meshes/tree.obj, position: [27.4, 33.0, 0], scale: 1.0}
    - {name: tree_24, class: tree, mesh: ../meshes/tree.obj, position: [76.2, 18.6, 0], scale: 1.0}
    - {name: tree_25, class: tree, cylinder: {radius: 0.35, height: 14}, position: [58.3, 29.0, 7]}
    - {name: tree_26, class: tree, cylinder: {radius: 0.55, height: 14}, position: [46.0, 27.9, 7]}
    - {name: tree_27, class: tree, cylinder: {radius: 0.35, height: 14}, position: [58.0, 37.8, 7]}
    - {name: tree_28, class: tree, mesh: ../meshes/tree.obj, position: [32.9, 45.6, 0], scale: 1.1}
    - {name: tree_29, class: tree, mesh: ../meshes/tree.obj, position: [104.0, 42.9, 0], scale: 1.0}
    - {name: tree_30, class: tree, mesh: ../meshes/tree.obj, position: [61.7, 44.2, 0], scale: 1.1}
    - {name: tree_31, class: tree, cylinder: {radius: 0.35, height: 14}, position: [88.2, 41.5, 7]}
    - {name: tree_32, class: tree, mesh: ../meshes/tree.obj, position: [45.7, 41.3, 0], scale: 1.2}
    - {name: tree_33, class: tree, cylinder: {radius: 0.45, height: 14}, position: [101.9, 27.9, 7]}
    - {name: tree_34, class: tree, mesh: ../meshes/tree.obj, position: [90.8, 20.6, 0], scale: 1.1}
    - {name: tree_35, class: tree, mesh: ../meshes/tree.obj, position: [58.0, 22.4, 0], scale: 1.2}
    - {name: tree_36, class: tree, cylinder: {radius: 0.45, height: 14}, position: [82.4, 19.5, 7]}
    - {name: tree_37, class: tree, cylinder: {radius: 0.45, height: 14}, position: [74.5, 27.5, 7]}
    - {name: tree_38, class: tree, mesh: ../meshes/tree.obj, position: [25.3, 40.3, 0], scale: 1.0}
    - {name: tree_39, class: tree, mesh: ../meshes/tree.obj, position: [54.5, 17.5, 0], scale: 1.0}
    - {name: tree_40, class: tree, cylinder: {radius: 0.45, height: 10}, position: [39.0, 44.2, 5]}
    - {name: tree_41, class: tree, cylinder: {radius: 0.55, height: 14}, position: [72.4, 41.0, 7]}
    - {name: tree_42, class: tree, cylinder: {radius: 0.55, height: 10}, position: [38.3, 20.7, 5]}
  power_lines:
    - {name: line_west, from: [10, 10, 9.5], to: [50, 10, 9.5], sag: 0.8, radius: 0.01,
       conductors: 3, spacing: 0.7}
    - {name: line_east, from: [50, 10, 9.5], to: [90, 10, 9.5], sag: 0.8, radius: 0.01,
       conductors: 3, spacing: 0.7}
