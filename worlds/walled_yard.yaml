# yaml-language-server: $schema=../docs/uavsim.schema.json
# A walled yard: a 12 m square behind 3 m walls with a 3 m gate in the west wall, a shed in
# its north-east corner and a 1.2 m pad south of the middle; a tree outside the gate.
# scenarios/yard_landing.yaml lands on the pad as a new user would write it.
world:
  name: walled_yard
  bounds: {min: [0, 0, 0], max: [40, 40, 15]}
  ground: {height: 0.0}
  objects:
    - {name: wall_north, class: building, box: {size: [12.4, 0.4, 3]}, position: [20, 26, 1.5]}
    - {name: wall_south, class: building, box: {size: [12.4, 0.4, 3]}, position: [20, 14, 1.5]}
    - {name: wall_east, class: building, box: {size: [0.4, 12.4, 3]}, position: [26, 20, 1.5]}
    - {name: wall_west_n, class: building, box: {size: [0.4, 4.7, 3]}, position: [14, 23.65, 1.5]}
    - {name: wall_west_s, class: building, box: {size: [0.4, 4.7, 3]}, position: [14, 16.35, 1.5]}
    - {name: shed, class: building, box: {size: [3, 3, 2.5]}, position: [23.5, 23.5, 1.25]}
    - {name: tree, class: tree, mesh: ../meshes/tree.obj, position: [9, 26, 0]}
  landing_pads:
    - {name: pad, position: [19, 18, 0.0], size: [1.2, 1.2]}
