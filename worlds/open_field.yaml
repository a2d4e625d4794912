# yaml-language-server: $schema=../docs/uavsim.schema.json
# An empty 100 m x 100 m x 100 m volume over flat ground: the inspection study's
# area without obstacles, for hover, step and tracking checks.
world:
  name: open_field
  bounds: {min: [0, 0, 0], max: [100, 100, 100]}
  ground: {height: 0.0}
