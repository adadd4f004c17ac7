#pragma once
/// \file RayMarks.h
/// Ray casting into one thread's sweep marks, shared by the crisp and the relaxed integrator:
/// misses near the sensor go to the dense near-field bitmap, the others to the hashed blocks.
/// Private to the map code.

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "Dda.h"
#include "NearFieldMarks.h"
#include "Parallel.h"
#include "SweepMarks.h"
#include "pvgrid/map/OccupancyOptions.h"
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

/// Casts the beams of the chunks this thread takes from `queue` into `marks`, the loop both
/// integrators share: the near-field cube is centred on the sweep's first origin; a Hit beam
/// within options.max_range (any range when it is < 0) goes to
/// hit(origin, point, buffer), which traces and marks it and returns traceAndMark's count; a
/// Hit beyond max_range marks free space up to max_range and a NoReturn beam up to
/// no_return_free_length (capped by a positive max_range), neither with a hit. Adds ray steps
/// and skipped beams (an end outside the grid).
template <class Hit>
void castBeamChunks(const Cloud& cloud, ChunkQueue& queue, const OccupancyOptions& options,
                    double inv_resolution, NearFieldMarks& near, SweepMarks& marks,
                    std::size_t& steps, std::size_t& skipped, Hit&& hit) {
  constexpr double kNoStop = std::numeric_limits<double>::infinity();
  const double resolution = options.resolution;
  const double max_range = options.max_range;
  double no_return_length = options.no_return_free_length;
  if (max_range > 0.0)
    no_return_length = std::min(no_return_length, max_range);
  std::vector<VoxelKey> buffer(4096);
  centerOnFirstOrigin(cloud, inv_resolution, near);
  std::size_t begin = 0;
  std::size_t end = 0;
  while (queue.next(begin, end)) {
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3f& origin = cloud.origins[i];
      const Eigen::Vector3f& point = cloud.points[i];
      long visited = 0;
      if (cloud.kinds[i] == BeamKind::Hit) {
        if (max_range < 0.0 || octomapNorm(point - origin) <= max_range) {
          visited = hit(origin, point, buffer);
        } else {
          const Eigen::Vector3f cut = cutRay(origin, point, max_range);
          visited =
              traceAndMark(origin, cut, resolution, inv_resolution, kNoStop, buffer, near, marks);
        }
      } else if (cloud.kinds[i] == BeamKind::NoReturn && no_return_length > 0.0) {
        const Eigen::Vector3f cut = cutRay(origin, point, no_return_length);
        visited =
            traceAndMark(origin, cut, resolution, inv_resolution, kNoStop, buffer, near, marks);
      }
      if (visited < 0) {
        ++skipped;
      } else {
        steps += static_cast<std::size_t>(visited);
      }
    }
  }
  near.flushInto(marks);
}

}  // namespace pvgrid::detail
