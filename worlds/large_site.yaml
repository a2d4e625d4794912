# yaml-language-server: $schema=../docs/uavsim.schema.json
# A square kilometre of open ground, 100 m deep, with a few buildings and two masts: the
# scale of a transmission-line site, where the planner's grid is large and mostly empty.
# At the default 1 m resolution it has 1e8 cells; planning costs what the objects and the
# search touch, not the volume (docs/planning.md).
world:
  name: large_site
  bounds: {min: [0, 0, 0], max: [1000, 1000, 100]}
  ground: {height: 0.0}
  objects:
    - {name: block_1, class: building, box: {size: [40, 40, 60]}, position: [200, 160, 30]}
    - {name: block_2, class: building, box: {size: [30, 80, 80]}, position: [420, 320, 40]}
    - {name: block_3, class: building, box: {size: [60, 20, 50]}, position: [650, 480, 25]}
    - {name: mast_1, class: tower, cylinder: {radius: 2.0, height: 90}, position: [300, 240, 45]}
    - {name: mast_2, class: tower, cylinder: {radius: 2.0, height: 90}, position: [560, 420, 45]}
