# yaml-language-server: $schema=../docs/uavsim.schema.json
# A 40 m square of flat ground, 30 m high, with one 1 m landing pad in its middle: the
# precision-landing task of the gymnasium environments (scenarios/gym_landing.yaml).
world:
  name: landing_field
  bounds: {min: [0, 0, 0], max: [40, 40, 30]}
  ground: {height: 0.0}
  landing_pads:
    - {name: pad, position: [20, 20, 0.0], size: [1.0, 1.0]}
