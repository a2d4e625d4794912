# yaml-language-server: $schema=../docs/uavsim.schema.json
# A 1.2 km x 0.8 km site, 120 m deep, cut across by two walls as tall as the site (a dam, a
# cliff, a row of hangars), each with one 20 m gap, and a few blocks and a mast between them: a
# large grid (1.15e8 cells at 1 m) that a path can cross only through the gaps.
world:
  name: walled_site
  bounds: {min: [0, 0, 0], max: [1200, 800, 120]}
  ground: {height: 0.0}
  objects:
    # West wall at x = 400 m, gap between y = 300 and 320 m.
    - {name: west_wall_south, class: building, box: {size: [4, 300, 120]}, position: [400, 150, 60]}
    - {name: west_wall_north, class: building, box: {size: [4, 480, 120]}, position: [400, 560, 60]}
    # East wall at x = 800 m, gap between y = 560 and 580 m.
    - {name: east_wall_south, class: building, box: {size: [4, 560, 120]}, position: [800, 280, 60]}
    - {name: east_wall_north, class: building, box: {size: [4, 220, 120]}, position: [800, 690, 60]}
    - {name: depot, class: building, box: {size: [60, 40, 50]}, position: [220, 150, 25]}
    - {name: hangar, class: building, box: {size: [40, 80, 70]}, position: [600, 420, 35]}
    - {name: store, class: building, box: {size: [50, 50, 40]}, position: [1000, 650, 20]}
    - {name: mast, class: tower, cylinder: {radius: 2.0, height: 100}, position: [700, 480, 50]}
