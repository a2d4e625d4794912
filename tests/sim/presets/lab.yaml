# A laboratory flight room, 10 x 10 x 4 m, scaled for the 27 g Crazyflie as much as for the
# 2.5 kg f450: a pillar in the middle to fly around and a 0.5 m landing pad in one corner.
world:
  name: lab
  bounds: {min: [0, 0, 0], max: [10, 10, 4]}
  ground: {height: 0.0}
  objects:
    - {name: pillar, class: building, box: {size: [0.6, 0.6, 4.0]}, position: [5, 5, 2]}
  landing_pads:
    - {name: pad, position: [8.5, 8.5, 0.0], size: [0.5, 0.5]}
