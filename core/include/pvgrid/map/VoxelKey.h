#pragma once
/// \file VoxelKey.h
/// Integer cell coordinates of the voxel grid. Cell index = floor(x * (1 / resolution)) per axis,
/// computed exactly as OctoMap's coordToKey (a double product with the reciprocal, then floor), so
/// a pvgrid key equals an OctoMap key minus 32768 on every axis and cell sets compare exactly.

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace pvgrid {

/// Edge length of a block in cells (a block holds kBlockEdge^3 = 512 cells).
inline constexpr int kBlockEdge = 8;
/// log2(kBlockEdge).
inline constexpr int kBlockShift = 3;
/// Cells per block.
inline constexpr int kBlockCells = kBlockEdge * kBlockEdge * kBlockEdge;

/// The integer index of one cell (int32 per axis).
struct VoxelKey {
  /// Cell index along x.
  std::int32_t x = 0;
  /// Cell index along y.
  std::int32_t y = 0;
  /// Cell index along z.
  std::int32_t z = 0;

  /// Component by axis (0, 1, 2).
  std::int32_t operator[](int axis) const { return axis == 0 ? x : (axis == 1 ? y : z); }
  /// Mutable component by axis (0, 1, 2).
  std::int32_t& operator[](int axis) { return axis == 0 ? x : (axis == 1 ? y : z); }
  /// Equal on all three axes.
  friend bool operator==(const VoxelKey& a, const VoxelKey& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  }
  /// Not equal on some axis.
  friend bool operator!=(const VoxelKey& a, const VoxelKey& b) { return !(a == b); }
  /// Component-wise sum (an offset added to a key).
  friend VoxelKey operator+(const VoxelKey& a, const VoxelKey& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
  }
  /// Lexicographic (z, y, x) order, for sorted cell lists.
  friend bool operator<(const VoxelKey& a, const VoxelKey& b) {
    if (a.z != b.z)
      return a.z < b.z;
    if (a.y != b.y)
      return a.y < b.y;
    return a.x < b.x;
  }
};

/// The index of a block (a cell index shifted right by kBlockShift, i.e. floor division by 8).
using BlockKey = VoxelKey;

/// Hash of a key, for unordered containers of cells.
struct VoxelKeyHash {
  /// Mixes the three indices.
  std::size_t operator()(const VoxelKey& k) const {
    std::uint64_t h = static_cast<std::uint32_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint32_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h >> 29);
    h ^= static_cast<std::uint32_t>(k.z) * 0x165667B19E3779F9ull + (h >> 32);
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

/// Largest |cell index| accepted; coordinates beyond it are out of the grid (like OctoMap's
/// coordToKeyChecked, but about 2^30 cells instead of 2^15).
inline constexpr double kMaxCellIndex = 1073741823.0;

/// Cell index of one coordinate: floor(coordinate * inv_resolution), OctoMap's arithmetic.
inline std::int32_t cellIndexOf(double coordinate, double inv_resolution) {
  return static_cast<std::int32_t>(std::floor(inv_resolution * coordinate));
}

/// Like cellIndexOf, but false (and `index` untouched) when outside the grid or not finite.
inline bool cellIndexChecked(double coordinate, double inv_resolution, std::int32_t& index) {
  // floor(x) lies in [-kMaxCellIndex, kMaxCellIndex] exactly when x lies in [-kMaxCellIndex,
  // kMaxCellIndex + 1) (NaN fails); there, floor is truncation less one below zero. (Without
  // SSE4.1, std::floor is a dozen instructions; this runs once per beam end.)
  const double x = inv_resolution * coordinate;
  if (!(x >= -kMaxCellIndex && x < kMaxCellIndex + 1.0))
    return false;
  const std::int32_t truncated = static_cast<std::int32_t>(x);
  index = truncated - static_cast<std::int32_t>(static_cast<double>(truncated) > x);
  return true;
}

/// Centre coordinate of cell `index` along one axis: (index + 0.5) * resolution.
inline double cellCenterOf(std::int32_t index, double resolution) {
  return (static_cast<double>(index) + 0.5) * resolution;
}

/// The highest cell index along z whose centre lies at or below `max_z`: (k + 0.5) h <= max_z,
/// k <= max_z / h - 0.5 (clamped to the grid). The one rule every height cut uses (the views'
/// hidden ceiling, their cell counts, the exports), so that they agree at every height.
inline std::int32_t highestCellAtOrBelow(double max_z, double resolution) {
  const double k = std::floor(max_z / resolution - 0.5);
  return static_cast<std::int32_t>(k < -kMaxCellIndex  ? -kMaxCellIndex
                                   : k > kMaxCellIndex ? kMaxCellIndex
                                                       : k);
}

/// The block holding a cell.
inline BlockKey blockKeyOf(const VoxelKey& cell) {
  return {cell.x >> kBlockShift, cell.y >> kBlockShift, cell.z >> kBlockShift};
}

/// Linear index of a cell inside its block: x + 8 y + 64 z of the local coordinates.
inline int cellOffsetInBlock(const VoxelKey& cell) {
  constexpr int kMask = kBlockEdge - 1;
  return (cell.x & kMask) | ((cell.y & kMask) << kBlockShift) |
         ((cell.z & kMask) << (2 * kBlockShift));
}

/// The cell at linear index `offset` of block `block`.
inline VoxelKey cellKeyOf(const BlockKey& block, int offset) {
  constexpr int kMask = kBlockEdge - 1;
  return {block.x * kBlockEdge + (offset & kMask),
          block.y * kBlockEdge + ((offset >> kBlockShift) & kMask),
          block.z * kBlockEdge + (offset >> (2 * kBlockShift))};
}

}  // namespace pvgrid
