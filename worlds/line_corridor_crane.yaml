# yaml-language-server: $schema=../docs/uavsim.schema.json
# The line corridor (worlds/line_corridor.yaml) with a crane working under the span that the
# planner's prior map does not hold (`known: false`): a mast and a box boom across the way
# scenarios/corridor_goto.yaml flies (scenarios/replan_crane.yaml).
world:
  name: line_corridor_crane
  bounds: {min: [0, 0, 0], max: [100, 100, 45]}
  ground: {height: 0.0}
  objects:
    - {name: tower_a, class: tower, mesh: ../meshes/lattice_tower.obj, position: [25, 50, 0]}
    - {name: tower_b, class: tower, mesh: ../meshes/lattice_tower.obj, position: [75, 50, 0]}
    - {name: tree_1, class: tree, mesh: ../meshes/tree.obj, position: [35, 38, 0]}
    - {name: tree_2, class: tree, mesh: ../meshes/tree.obj, position: [44, 62, 0], scale: 1.3}
    - {name: tree_3, class: tree, mesh: ../meshes/tree.obj, position: [58, 40, 0], scale: 1.1}
    - {name: tree_4, class: tree, mesh: ../meshes/tree.obj, position: [66, 63, 0]}
    - {name: tree_5, class: tree, mesh: ../meshes/tree.obj, position: [88, 44, 0], scale: 1.2}
    - {name: substation, class: building, mesh: ../meshes/building.obj, position: [12, 62, 0],
       rpy_deg: [0, 0, 90]}
    - {name: shed, class: building, box: {size: [6, 4, 4]}, position: [52, 30, 2]}
    - {name: crane_mast, class: generic, known: false, box: {size: [1.2, 1.2, 27.6]},
       position: [36, 45, 13.8]}
    - {name: crane_boom, class: generic, known: false, box: {size: [14, 1.2, 1.2]},
       position: [43, 45, 27]}
  power_lines:
    - {name: line_a, from: [25, 50, 25.5], to: [75, 50, 25.5], sag: 1.5, radius: 0.015,
       conductors: 3, spacing: 6.0}
    - {name: earth_wire, from: [25, 50, 31], to: [75, 50, 31], sag: 1.0, radius: 0.008,
       conductors: 2, spacing: 9.0}
