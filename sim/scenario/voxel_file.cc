#include "sim/scenario/voxel_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "sim/scenario/input_limits.h"

namespace uavsim::sim {
namespace {

// Cell corners are origin + R * index in double: with R too small beside the coordinates
// the grid reaches, neighbouring corners round together and the cells lose their shape or
// vanish (R = 1e-15 at 30 m left no triangle). R must be at least this fraction of the
// largest |coordinate| (or of 1 m): rounding then moves a corner by at most 0.11% of a cell.
constexpr double kMinRelativeResolution = 1e-13;

// The largest |coordinate| of the grid's corners, at least 1 m; infinite when R * size
// overflows (R is then far above any bound).
double gridMagnitude_m(const VoxelShape& v) {
  double reach = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double far = v.origin_m[a] + v.resolution_m * v.size_cells[a];
    reach = std::max({reach, std::abs(v.origin_m[a]), std::abs(far)});
  }
  return reach;
}

std::int64_t key(const Eigen::Vector3i& c, const Eigen::Vector3i& size) {
  return (static_cast<std::int64_t>(c.z()) * size.y() + c.y()) * size.x() + c.x();
}

// The faces of occupied cells that border a free (or outside) cell, two triangles
// each, wound outwards.
std::shared_ptr<const TriangleMesh> surfaceOf(const VoxelShape& v,
                                              const std::unordered_set<std::int64_t>& occupied) {
  auto mesh = std::make_shared<TriangleMesh>();
  const auto isOccupied = [&](const Eigen::Vector3i& c) {
    if ((c.array() < 0).any() || (c.array() >= v.size_cells.array()).any()) return false;
    return occupied.count(key(c, v.size_cells)) > 0;
  };
  for (const Eigen::Vector3i& c : v.cells) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector3i n = c;
        n[axis] += side ? 1 : -1;
        if (isOccupied(n)) continue;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        Eigen::Vector3d corner = v.origin_m + v.resolution_m * c.cast<double>();
        corner[axis] += side ? v.resolution_m : 0.0;
        Eigen::Vector3d du = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
        du[u] = v.resolution_m;
        dw[w] = v.resolution_m;
        const int base = static_cast<int>(mesh->vertices_m.size());
        mesh->vertices_m.insert(mesh->vertices_m.end(),
                                {corner, corner + du, corner + du + dw, corner + dw});
        // (u, w, axis) is right-handed, so u x w points along +axis.
        if (side) {
          mesh->triangles.push_back({base, base + 1, base + 2});
          mesh->triangles.push_back({base, base + 2, base + 3});
        } else {
          mesh->triangles.push_back({base, base + 2, base + 1});
          mesh->triangles.push_back({base, base + 3, base + 2});
        }
      }
    }
  }
  return mesh;
}

}  // namespace

VoxelShape readVoxelFile(const std::string& path, const LoadOptions& options) {
  // A FIFO or a device would block or never end.
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw VoxelFileError(path + ": error: cannot be read (file not found)");
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw VoxelFileError(path + ": error: not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw VoxelFileError(path + ": error: cannot be read");
  VoxelShape v;
  v.file = path;
  std::string line;
  int line_no = 0;
  int resolution_line = 0, origin_line = 0;
  bool have_header = false;
  bool in_cells = false;
  std::unordered_set<std::int64_t> occupied;
  const auto fail = [&](const std::string& what) {
    throw VoxelFileError(path + ":" + std::to_string(line_no) + ": error: " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string first;
    if (!(words >> first) || first[0] == '#') continue;
    std::string rest;
    const auto noTrailing = [&] {
      if (words >> rest) fail("unexpected '" + rest + "' at the end of the line");
    };
    if (!have_header) {
      int w = 0, h = 0, d = 0;
      if (first != "voxel" || !(words >> w >> h >> d)) {
        fail("expected the header 'voxel W H D' (cell counts along x, y, z)");
      }
      if (w <= 0 || h <= 0 || d <= 0) fail("cell counts must be positive integers");
      noTrailing();
      const double cells = static_cast<double>(w) * h * d;
      if (cells > static_cast<double>(InputLimits::kMaxVoxelGridCells)) {
        fail("a grid of " + formatCount(cells) + " cells; at most 2^40 (cell keys are 64-bit)");
      }
      v.size_cells = {w, h, d};
      have_header = true;
      continue;
    }
    if (first == "resolution" && !in_cells) {
      if (resolution_line > 0) {
        fail("a second 'resolution' line (the first is line " + std::to_string(resolution_line) +
             ")");
      }
      if (!(words >> v.resolution_m) || !std::isfinite(v.resolution_m) || v.resolution_m <= 0) {
        fail("expected 'resolution R' with R > 0 (metres per cell)");
      }
      noTrailing();
      resolution_line = line_no;
      continue;
    }
    if (first == "origin" && !in_cells) {
      if (origin_line > 0) {
        fail("a second 'origin' line (the first is line " + std::to_string(origin_line) + ")");
      }
      if (!(words >> v.origin_m.x() >> v.origin_m.y() >> v.origin_m.z()) ||
          !v.origin_m.allFinite()) {
        fail("expected 'origin X Y Z' (metres)");
      }
      noTrailing();
      origin_line = line_no;
      continue;
    }
    in_cells = true;
    std::istringstream cell_words(line);
    long long i = 0, j = 0, k = 0;
    if (!(cell_words >> i >> j >> k)) {
      fail("expected an occupied cell 'i j k' (0-based integers), got '" + line + "'");
    }
    if (cell_words >> rest) fail("unexpected '" + rest + "' after the cell");
    if (i < 0 || j < 0 || k < 0 || i >= v.size_cells.x() || j >= v.size_cells.y() ||
        k >= v.size_cells.z()) {
      std::ostringstream m;
      m << "cell " << i << " " << j << " " << k << " is outside the grid " << v.size_cells.x()
        << " x " << v.size_cells.y() << " x " << v.size_cells.z();
      fail(m.str());
    }
    const Eigen::Vector3i c(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
    if (occupied.insert(key(c, v.size_cells)).second) v.cells.push_back(c);
    if (!options.allow_large &&
        static_cast<std::int64_t>(v.cells.size()) > InputLimits::kMaxVoxelsPerFile) {
      fail("more than " + formatCount(InputLimits::kMaxVoxelsPerFile) +
           " occupied cells; at most that many per voxel file (--allow-large lifts this)");
    }
  }
  if (!have_header) {
    line_no = std::max(line_no, 1);
    fail("empty voxel file: expected the header 'voxel W H D'");
  }
  const double magnitude_m = gridMagnitude_m(v);
  if (std::isfinite(magnitude_m) && v.resolution_m < kMinRelativeResolution * magnitude_m) {
    // At the resolution line, or at the origin's when the default resolution is too small.
    line_no = resolution_line > 0 ? resolution_line : origin_line;
    std::ostringstream m;
    m << "resolution " << v.resolution_m << " m is too small for a grid whose coordinates reach "
      << magnitude_m << " m: its cell corners would round together or out of shape in double "
      << "precision; expected a resolution of at least " << kMinRelativeResolution * magnitude_m
      << " m (" << kMinRelativeResolution << " x max(1 m, the largest |coordinate| of the grid))";
    fail(m.str());
  }
  if (v.cells.empty()) {
    line_no = std::max(line_no, 1);
    fail("no occupied cells: a voxel object needs at least one 'i j k' line");
  }
  // Every exposed face is two triangles: at most 12 per cell, known before building.
  std::int64_t faces = 0;
  for (const Eigen::Vector3i& c : v.cells) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        Eigen::Vector3i n = c;
        n[axis] += side ? 1 : -1;
        const bool inside = (n.array() >= 0).all() && (n.array() < v.size_cells.array()).all();
        if (!inside || occupied.count(key(n, v.size_cells)) == 0) ++faces;
      }
    }
  }
  if (!options.allow_large && 2 * faces > InputLimits::kMaxTrianglesPerMesh) {
    fail("the surface of the occupied cells is " + formatCount(2.0 * faces) +
         " triangles; at most " + formatCount(InputLimits::kMaxTrianglesPerMesh) +
         " per mesh (--allow-large lifts this)");
  }
  v.surface = surfaceOf(v, occupied);
  return v;
}

}  // namespace uavsim::sim
