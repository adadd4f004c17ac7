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

/// Marks `count` cells outside the near-field cube as crossed in the hashed blocks, looking a
/// block up only when a cell is in another block than the one before it (cells of one ray).
inline void markFarCells(const VoxelKey* keys, long count, SweepMarks& marks) {
  BlockKey current{0, 0, 0};
  std::uint64_t* words = nullptr;
  for (long i = 0; i < count; ++i) {
    const VoxelKey& key = keys[i];
    const BlockKey block = blockKeyOf(key);
    if (words == nullptr || block != current) {
      words = marks.at(block).miss.words;
      current = block;
    }
    const int offset = cellOffsetInBlock(key);
    words[offset >> 6] |= std::uint64_t(1) << (offset & 63);
  }
}

/// A bound on the cells the DDA of a ray between cells a and b visits: one per unit of
/// Manhattan distance plus the origin's cell, plus slack: when rounding makes the walk pass
/// beside the end cell it visits one more cell before the length rule stops it (about 1 ray in
/// 5,000 whose end lies within a few float steps of a cell corner; never two more).
inline std::size_t maxVisitedCells(const VoxelKey& a, const VoxelKey& b) {
  constexpr std::size_t kSlack = 3;
  return std::size_t(std::abs(long(b.x) - a.x)) + std::size_t(std::abs(long(b.y) - a.y)) +
         std::size_t(std::abs(long(b.z) - a.z)) + 1 + kSlack;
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
  const std::size_t bound = maxVisitedCells(a, b);
  if (buffer.size() < bound)
    buffer.resize(2 * bound);
  VoxelKey* out = buffer.data();
  const NearFieldMarks::Cursor cursor = near.cursor();
  const long visited = traceFreeCells(origin, end, resolution, inv_resolution, stop,
                                      [&out, cursor](const VoxelKey& key, bool) {
                                        if (!cursor.mark(key))
                                          *out++ = key;
                                      });
  markFarCells(buffer.data(), out - buffer.data(), marks);
  return visited;
}

/// One ray to trace: its free cells from `origin` towards `end`, entered before `stop`.
struct TraceJob {
  /// Start of the ray (the sensor).
  Eigen::Vector3f origin;
  /// End of the ray (its end cell is not visited).
  Eigen::Vector3f end;
  /// As traceFreeCells' stop_distance.
  double stop;
};

/// Traces every job as traceAndMark does, with the same marks, and adds the visited cells to
/// `steps` and the jobs with an end outside the grid to `skipped`. On CPUs with AVX2 the DDA
/// runs four rays at a time (BatchTrace.cpp), with OctoMap's arithmetic in every lane.
void traceAndMarkAll(const std::vector<TraceJob>& jobs, double resolution, double inv_resolution,
                     NearFieldMarks& near, LaneBuffers& lanes, SweepMarks& marks,
                     std::size_t& steps, std::size_t& skipped);

/// Casts the beams of the chunks worker `worker` takes from `queue` into `marks`, the loop both
/// integrators share: the near-field cube is centred on the sweep's first origin; a Hit beam
/// within options.max_range (any range when it is < 0) goes to hit(origin, point), which handles
/// its end point and returns the distance at which its free cells stop (+infinity for all of
/// them); a Hit beyond max_range marks free space up to max_range and a NoReturn beam up to
/// no_return_free_length (capped by a positive max_range), neither with a hit. The free cells of
/// a chunk's beams are then traced by traceAndMarkAll. Adds ray steps and skipped beams (an end
/// outside the grid).
template <class Hit>
void castBeamChunks(const Cloud& cloud, ChunkQueue& queue, int worker,
                    const OccupancyOptions& options, double inv_resolution, NearFieldMarks& near,
                    LaneBuffers& lanes, SweepMarks& marks, std::size_t& steps, std::size_t& skipped,
                    Hit&& hit) {
  constexpr double kNoStop = std::numeric_limits<double>::infinity();
  const double resolution = options.resolution;
  const double max_range = options.max_range;
  double no_return_length = options.no_return_free_length;
  if (max_range > 0.0)
    no_return_length = std::min(no_return_length, max_range);
  std::vector<TraceJob> jobs;
  jobs.reserve(kBeamChunk);
  centerOnFirstOrigin(cloud, inv_resolution, near);
  std::size_t begin = 0;
  std::size_t end = 0;
  while (queue.next(worker, begin, end)) {
    jobs.clear();
    for (std::size_t i = begin; i < end; ++i) {
      const Eigen::Vector3f& origin = cloud.origins[i];
      const Eigen::Vector3f& point = cloud.points[i];
      if (cloud.kinds[i] == BeamKind::Hit) {
        if (max_range < 0.0 || octomapNorm(point - origin) <= max_range)
          jobs.push_back({origin, point, hit(origin, point)});
        else
          jobs.push_back({origin, cutRay(origin, point, max_range), kNoStop});
      } else if (cloud.kinds[i] == BeamKind::NoReturn && no_return_length > 0.0) {
        jobs.push_back({origin, cutRay(origin, point, no_return_length), kNoStop});
      }
    }
    traceAndMarkAll(jobs, resolution, inv_resolution, near, lanes, marks, steps, skipped);
  }
  near.flushInto(marks);
}

}  // namespace pvgrid::detail
