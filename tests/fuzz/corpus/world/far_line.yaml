world:
  name: w
  bounds: {min: [0, 0, 0], max: [100, 100, 45]}
  power_lines:
    - {name: l, from: [25, 50, 1e7], to: [75, 50, 10], sag: 1e6}
