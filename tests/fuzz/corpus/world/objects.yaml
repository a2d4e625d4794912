world:
  name: w
  bounds: {min: [0, 0, 0], max: [100, 100, 45]}
  objects:
    - {name: v, voxels: {file: x.vox}, position: [0, 0, 0]}
    - {name: b, box: {size: [1, 1, 1]}, position: [1e9, 0, 0]}
