#pragma once
/// \file RayMarks.h
/// Ray casting into one thread's sweep marks, shared by the crisp and the relaxed integrator:
/// misses near the sensor go to the dense near-field bitmap, the others to the hashed blocks.
/// Private to the map code.

#include <cstdlib>
#include <vector>

#include <Eigen/Core>

#include "Dda.h"
#include "NearFieldMarks.h"
#include "SweepMarks.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::detail {

/// Beams per chunk handed to a thread (a few hundred microseconds of ray casting).
inline constexpr std::size_t kBeamChunk = 2048;

/// Centres `near` on the first origin of `cloud` that lies in the grid (a sweep's origins lie
/// close together, so every thread uses the same cube); leaves it unchanged when none does.
inline void centerOnFirstOrigin(const Cloud& cloud, double inv_resolution, NearFieldMarks& near) {
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    VoxelKey center;
    if (keyOfChecked(cloud.origins[i], inv_resolution, center)) {
      near.center(center);
      return;
    }
  }
}

/// Traces the free cells of one ray up to `stop` (as traceFreeCells; +infinity for OctoMap's
/// behaviour): cells near the sensor are marked in the dense near-field bitmap, the others are
/// stored in `buffer` (the DDA loop makes no calls, so its doubles stay in registers) and then
/// marked in the hashed blocks, looking a block up only when the ray enters it. The same marks
/// as marking every cell in `marks` directly; returns traceFreeCells' count.
inline long traceAndMark(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                         double resolution, double inv_resolution, double stop,
                         std::vector<VoxelKey>& buffer, NearFieldMarks& near, SweepMarks& marks) {
  VoxelKey a;
  VoxelKey b;
  if (!keyOfChecked(origin, inv_resolution, a) || !keyOfChecked(end, inv_resolution, b))
    return -1;
  // The DDA visits at most one cell per unit of Manhattan distance, plus the origin's cell.
  const std::size_t bound = std::size_t(std::abs(long(b.x) - a.x)) +
                            std::size_t(std::abs(long(b.y) - a.y)) +
                            std::size_t(std::abs(long(b.z) - a.z)) + 1;
  if (buffer.size() < bound)
    buffer.resize(2 * bound);
  VoxelKey* out = buffer.data();
  const NearFieldMarks::Cursor cursor = near.cursor();
  const long visited = traceFreeCells(origin, end, resolution, inv_resolution, stop,
                                      [&out, cursor](const VoxelKey& key, bool) {
                                        if (!cursor.mark(key))
                                          *out++ = key;
                                      });
  const long far = out - buffer.data();
  BlockKey current{0, 0, 0};
  std::uint64_t* words = nullptr;
  for (long i = 0; i < far; ++i) {
    const VoxelKey& key = buffer[i];
    const BlockKey block = blockKeyOf(key);
    if (words == nullptr || block != current) {
      words = marks.at(block).miss.words;
      current = block;
    }
    const int offset = cellOffsetInBlock(key);
    words[offset >> 6] |= std::uint64_t(1) << (offset & 63);
  }
  return visited;
}

}  // namespace pvgrid::detail
