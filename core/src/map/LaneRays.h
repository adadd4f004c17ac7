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

/// Gives every field of a queue room for n rays and a lane group of padding (the AVX-512 start
/// stores whole lane groups past the queue's end).
template <typename... Fields>
void reserveQueueFields(std::size_t n, Fields*... fields) {
  const std::size_t capacity = n + kMaxLanes;
  ((fields->size() < capacity ? fields->resize(capacity) : void()), ...);
}

/// The near pass's queue of started rays, field by field (NearLanes' form: keys packed and
/// mirrored; `ray` is a ray's index among the LaneFeeder's started rays), so that the AVX-512
/// pass fills all its ended lanes at once with one expanding load per field.
struct NearQueue {
  std::vector<double> tx, ty, tz, dx, dy, dz, length;
  std::vector<std::int64_t> key, end, mirror, ray;
  /// Rays queued.
  std::size_t size = 0;

  /// Makes room for n rays and empties the queue.
  void reset(std::size_t n) {
    reserveQueueFields(n, &tx, &ty, &tz, &dx, &dy, &dz, &length, &key, &end, &mirror, &ray);
    size = 0;
  }
};

/// The AVX-512 near pass's queue of rays whose number of steps is known when they start: their
/// end cell lies in the cube and their end point clear of its cell's faces
/// (LaneFeeder::startNearInLanesAvx512), so OctoMap's loop reaches the end cell after exactly
/// as many steps as the cells lie apart, and none of its tests can end the ray before. The
/// pass runs them without those tests: NearQueue's fields without the length and the end cell,
/// and the cells each ray has left to visit.
struct CountedNearQueue {
  std::vector<double> tx, ty, tz, dx, dy, dz;
  std::vector<std::int64_t> key, mirror, remaining;
  /// Rays queued, and the sum of their `remaining`.
  std::size_t size = 0;
  std::size_t cells = 0;

  /// Makes room for n rays and empties the queue.
  void reset(std::size_t n) {
    reserveQueueFields(n, &tx, &ty, &tz, &dx, &dy, &dz, &key, &mirror, &remaining);
    size = 0;
    cells = 0;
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
  /// The eight-lane pass's rays of known length (LaneFeeder::startNearInLanesAvx512).
  CountedNearQueue counted_rays;
  /// The rays the near pass handed on (they left the cube, or started outside it).
  std::vector<LaneRay> far_rays;
  std::vector<VoxelKey> far[kLanes];
};

}  // namespace pvgrid::detail
