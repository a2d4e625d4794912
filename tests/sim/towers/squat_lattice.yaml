# A squat, broad tower: the project's lattice stretched to 1.3 times its width across the line,
# 0.9 times its arms and 0.75 times its height (8.1 m at the foot, 23.3 m tall, its arms 6.8 m
# out), yawed 60 degrees, with a tree near its foot: a tower of another height and footprint than
# those the inspect_tower pattern was measured on (tests/sim/flight/inspect_tower_test.cc).
world:
  name: squat_lattice
  bounds: {min: [0, 0, 0], max: [70, 70, 35]}
  ground: {height: 0.0}
  objects:
    - {name: pylon, class: tower, mesh: ../../../meshes/lattice_tower.obj, position: [35, 35, 0],
       rpy_deg: [0, 0, 60], scale: [1.3, 0.9, 0.75]}
    - {name: oak, class: tree, mesh: ../../../meshes/tree.obj, position: [50, 22, 0]}
