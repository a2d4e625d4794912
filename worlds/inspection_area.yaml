# yaml-language-server: $schema=../docs/uavsim.schema.json
# The inspection study's area (inspection_astar_pid.txt, "simulation experiments"):
# 100 m x 100 m x 100 m with trees, buildings and hills, and a straight transmission
# line at 10 m height spanning 50 m, carried by two poles. The study's mission runs
# from (0, 0, 10) to (100, 100, 10), across the line.
world:
  name: inspection_area
  bounds: {min: [0, 0, 0], max: [100, 100, 100]}
  ground: {height: 0.0}
  objects:
    - {name: hill_sw, class: hill, mesh: ../meshes/hill.obj, position: [22, 78, 0]}
    - {name: hill_ne, class: hill, mesh: ../meshes/hill.obj, position: [80, 25, 0],
       scale: [1.0, 1.0, 1.5], rpy_deg: [0, 0, 90]}
    - {name: house_1, class: building, mesh: ../meshes/building.obj, position: [30, 20, 0]}
    - {name: house_2, class: building, mesh: ../meshes/building.obj, position: [48, 38, 0],
       rpy_deg: [0, 0, 35]}
    - {name: depot, class: building, box: {size: [14, 10, 12]}, position: [70, 78, 6]}
    - {name: warehouse, class: building, box: {size: [10, 18, 9]}, position: [12, 45, 4.5]}
    - {name: tree_1, class: tree, mesh: ../meshes/tree.obj, position: [15, 12, 0]}
    - {name: tree_2, class: tree, mesh: ../meshes/tree.obj, position: [24, 30, 0], scale: 1.3}
    - {name: tree_3, class: tree, mesh: ../meshes/tree.obj, position: [40, 52, 0]}
    - {name: tree_4, class: tree, mesh: ../meshes/tree.obj, position: [56, 50, 0], scale: 1.2}
    - {name: tree_5, class: tree, mesh: ../meshes/tree.obj, position: [62, 66, 0]}
    - {name: tree_6, class: tree, mesh: ../meshes/tree.obj, position: [84, 88, 0], scale: 1.4}
    - {name: tree_7, class: tree, mesh: ../meshes/tree.obj, position: [90, 60, 0]}
    - {name: tree_8, class: tree, mesh: ../meshes/tree.obj, position: [36, 8, 0], scale: 0.8}
    - {name: pole_w, class: tower, cylinder: {radius: 0.25, height: 10.5}, position: [25, 60, 5.25]}
    - {name: pole_e, class: tower, cylinder: {radius: 0.25, height: 10.5}, position: [75, 60, 5.25]}
  power_lines:
    - {name: line_a, from: [25, 60, 10], to: [75, 60, 10], sag: 0.0, radius: 0.015}
