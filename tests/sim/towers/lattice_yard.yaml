# A yard with the project's lattice tower at 0.6 scale (18.6 m, its cross-arms 4.5 m out) and
# yawed 30 degrees, a feed conductor leaving it at 15 m and a shed nearby: a tower the
# inspect_tower pattern was not tuned on (tests/sim/flight/inspect_tower_test.cc).
world:
  name: lattice_yard
  bounds: {min: [0, 0, 0], max: [60, 60, 30]}
  ground: {height: 0.0}
  objects:
    - {name: mast, class: tower, mesh: ../../../meshes/lattice_tower.obj, position: [30, 30, 0],
       rpy_deg: [0, 0, 30], scale: 0.6}
    - {name: shed, class: building, box: {size: [4, 4, 4]}, position: [12, 44, 2]}
  power_lines:
    - {name: feed, from: [32.3, 31.3, 15.3], to: [58, 46, 15], sag: 0.5, radius: 0.015}
