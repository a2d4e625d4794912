# yaml-language-server: $schema=../docs/uavsim.schema.json
# A forest of real tree meshes (meshes/tree.obj, 400 triangles each, instanced at five scales),
# 120 m long and 50 m wide. Known to the planner: two rows along the sides and trees scattered
# off the axis. Unknown (`known: false`), across the straight line the first plan takes: four
# mesh trees, a shed (meshes/building.obj), a parked truck (a box) and a pole (a cylinder),
# which only a range sensor finds in flight (scenarios/replan_forest_meshes.yaml).
world:
  name: forest_meshes
  bounds: {min: [0, 0, 0], max: [120, 50, 25]}
  ground: {height: 0.0}
  objects:
    - {name: row_s_1, class: tree, mesh: ../meshes/tree.obj, position: [10, 5, 0]}
    - {name: row_s_2, class: tree, mesh: ../meshes/tree.obj, position: [20, 7, 0], scale: 1.1}
    - {name: row_s_3, class: tree, mesh: ../meshes/tree.obj, position: [30, 5, 0], scale: 0.9}
    - {name: row_s_4, class: tree, mesh: ../meshes/tree.obj, position: [40, 7, 0], scale: 1.2}
    - {name: row_s_5, class: tree, mesh: ../meshes/tree.obj, position: [50, 5, 0], scale: 0.8}
    - {name: row_s_6, class: tree, mesh: ../meshes/tree.obj, position: [60, 7, 0]}
    - {name: row_s_7, class: tree, mesh: ../meshes/tree.obj, position: [70, 5, 0], scale: 1.1}
    - {name: row_s_8, class: tree, mesh: ../meshes/tree.obj, position: [80, 7, 0], scale: 0.9}
    - {name: row_s_9, class: tree, mesh: ../meshes/tree.obj, position: [90, 5, 0], scale: 1.2}
    - {name: row_s_10, class: tree, mesh: ../meshes/tree.obj, position: [100, 7, 0], scale: 0.8}
    - {name: row_s_11, class: tree, mesh: ../meshes/tree.obj, position: [110, 5, 0]}
    - {name: row_n_1, class: tree, mesh: ../meshes/tree.obj, position: [13, 43, 0], scale: 1.1}
    - {name: row_n_2, class: tree, mesh: ../meshes/tree.obj, position: [23, 45, 0], scale: 0.9}
    - {name: row_n_3, class: tree, mesh: ../meshes/tree.obj, position: [33, 43, 0], scale: 1.2}
    - {name: row_n_4, class: tree, mesh: ../meshes/tree.obj, position: [43, 45, 0], scale: 0.8}
    - {name: row_n_5, class: tree, mesh: ../meshes/tree.obj, position: [53, 43, 0]}
    - {name: row_n_6, class: tree, mesh: ../meshes/tree.obj, position: [63, 45, 0], scale: 1.1}
    - {name: row_n_7, class: tree, mesh: ../meshes/tree.obj, position: [73, 43, 0], scale: 0.9}
    - {name: row_n_8, class: tree, mesh: ../meshes/tree.obj, position: [83, 45, 0], scale: 1.2}
    - {name: row_n_9, class: tree, mesh: ../meshes/tree.obj, position: [93, 43, 0], scale: 0.8}
    - {name: row_n_10, class: tree, mesh: ../meshes/tree.obj, position: [103, 45, 0]}
    - {name: row_n_11, class: tree, mesh: ../meshes/tree.obj, position: [113, 43, 0], scale: 1.1}
    - {name: scatter_1, class: tree, mesh: ../meshes/tree.obj, position: [20, 14, 0], scale: 0.9}
    - {name: scatter_2, class: tree, mesh: ../meshes/tree.obj, position: [27, 36, 0], scale: 1.2}
    - {name: scatter_3, class: tree, mesh: ../meshes/tree.obj, position: [41, 15, 0], scale: 0.8}
    - {name: scatter_4, class: tree, mesh: ../meshes/tree.obj, position: [52, 35, 0]}
    - {name: scatter_5, class: tree, mesh: ../meshes/tree.obj, position: [67, 13, 0], scale: 1.1}
    - {name: scatter_6, class: tree, mesh: ../meshes/tree.obj, position: [74, 37, 0], scale: 0.9}
    - {name: scatter_7, class: tree, mesh: ../meshes/tree.obj, position: [88, 15, 0], scale: 1.2}
    - {name: scatter_8, class: tree, mesh: ../meshes/tree.obj, position: [102, 35, 0], scale: 0.8}
    - {name: scatter_9, class: tree, mesh: ../meshes/tree.obj, position: [109, 14, 0]}
    # Across the first plan: unknown.
    - {name: unknown_tree_1, class: tree, known: false, mesh: ../meshes/tree.obj, position: [28, 25, 0]}
    - {name: unknown_tree_2, class: tree, known: false, mesh: ../meshes/tree.obj, position: [31, 31, 0],
       scale: 1.1}
    - {name: unknown_shed, class: building, known: false, mesh: ../meshes/building.obj,
       position: [50, 23, 0], rpy_deg: [0, 0, 90]}
    - {name: unknown_tree_3, class: tree, known: false, mesh: ../meshes/tree.obj, position: [64, 27, 0],
       scale: 0.9}
    - {name: unknown_truck, class: generic, known: false, box: {size: [7, 2.5, 3]},
       position: [80, 24, 1.5], rpy_deg: [0, 0, 20]}
    - {name: unknown_tree_4, class: tree, known: false, mesh: ../meshes/tree.obj, position: [92, 22, 0]}
    - {name: unknown_pole, class: generic, known: false, cylinder: {radius: 0.3, height: 12},
       position: [100, 26, 6]}
