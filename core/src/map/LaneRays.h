#pragma once
/// \file LaneRays.h
/// Started rays waiting for a lane of the DDA loops, and the per-thread buffers that hold them
/// between chunks (kept in IntegrationScratch, so worker threads find them again from sweep to
/// sweep). Private to the map code.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// Lanes of the AVX2 loops.
constexpr int kLanes = 4;
/// Lanes of the widest loop (the near pass in AVX-512 registers).
constexpr int kMaxLanes = 8;

/// A started ray waiting for a lane (DdaStart, keys relative to the cube).
struct LaneRay {
  double tx, ty, tz, dx, dy, dz, length, stop;
  std::int64_t kx, ky, kz, sx, sy, sz, ex, ey, ez, remaining;
  /// Most cells the ray visits (maxVisitedCells).
  std::size_t bound;
};

/// The near pass's queue of started rays, field by field (NearLanes' form: keys packed and
/// mirrored; `ray` is a ray's index among the LaneFeeder's started rays), so that the AVX-512
/// pass fills all its ended lanes at once with one expanding load per field.
struct NearQueue {
  std::vector<double> tx, ty, tz, dx, dy, dz, length;
  std::vector<std::int64_t> key, end, mirror, ray;
  /// Rays queued.
  std::size_t size = 0;

  /// Makes room for n rays (and a lane group of padding) and empties the queue.
  void reset(std::size_t n) {
    const std::size_t capacity = n + kMaxLanes;
    if (tx.size() < capacity) {
      for (std::vector<double>* v : {&tx, &ty, &tz, &dx, &dy, &dz, &length})
        v->resize(capacity);
      for (std::vector<std::int64_t>* v : {&key, &end, &mirror, &ray})
        v->resize(capacity);
    }
    size = 0;
  }
};

/// The buffers of LaneFeeder (the scalar loop uses far[0]), one per worker thread, kept from
/// chunk to chunk and sweep to sweep (a chunk takes a few hundred microseconds; allocating them
/// anew, as each sweep's new worker thread did with thread-local buffers, took several percent
/// of that).
struct LaneBuffers {
  std::vector<LaneRay> rays;
  /// The near pass's queue of rays, as LaneFeeder::queueNearRays (four-lane pass) or
  /// LaneFeeder::startNearInLanesAvx512 (eight-lane pass) leaves it.
  NearQueue near_rays;
  /// The rays the near pass handed on (they left the cube, or started outside it).
  std::vector<LaneRay> far_rays;
  std::vector<VoxelKey> far[kLanes];
};

}  // namespace pvgrid::detail
