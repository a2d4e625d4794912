#pragma once

#include <stdexcept>
#include <string>

#include "sim/model/world.h"
#include "sim/scenario/input_limits.h"

namespace uavsim::sim {

// A malformed voxel file; what() is `FILE:LINE: error: ...`.
class VoxelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads a voxel file (SCENARIO_FORMAT.md, "Voxel file"): `voxel W H D`, optional
// `resolution R` and `origin X Y Z` lines, then one occupied cell `i j k` per line.
// Lines starting with '#' and blank lines are skipped; repeated cells count once. R must be
// at least 1e-13 x max(1 m, the largest |coordinate| of the grid's corners): finer cells
// lose their shape to rounding in double precision.
// Also builds the boundary surface of the occupied cells. Throws VoxelFileError.
VoxelShape readVoxelFile(const std::string& path, const LoadOptions& options = {});

}  // namespace uavsim::sim
