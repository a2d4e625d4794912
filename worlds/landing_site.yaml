# yaml-language-server: $schema=../docs/uavsim.schema.json
# A landing site: a 1.2 m pad inside a U of walls open to the west (a concave
# obstacle that traps a pure potential field), a tree, and a roof overhanging the
# pad's east side at 4 m.
world:
  name: landing_site
  bounds: {min: [0, 0, 0], max: [40, 40, 20]}
  ground: {height: 0.0}
  objects:
    - {name: wall_east, class: building, box: {size: [1, 12, 6]}, position: [27, 20, 3]}
    - {name: wall_north, class: building, box: {size: [10, 1, 6]}, position: [22.5, 26, 3]}
    - {name: wall_south, class: building, box: {size: [10, 1, 6]}, position: [22.5, 14, 3]}
    - {name: canopy, class: building, box: {size: [4, 8, 0.3]}, position: [25, 20, 4.15]}
    - {name: tree_1, class: tree, mesh: ../meshes/tree.obj, position: [10, 30, 0]}
    - {name: tree_2, class: tree, mesh: ../meshes/tree.obj, position: [12, 9, 0], scale: 0.9}
  landing_pads:
    - {name: pad_a, position: [22, 20, 0.0], size: [1.2, 1.2]}
