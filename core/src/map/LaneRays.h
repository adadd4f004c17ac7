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

/// A started ray in the near pass's form (NearLanes: key packed and mirrored; `ray` is its
/// index among the LaneFeeder's started rays).
struct NearRay {
  double tx, ty, tz, dx, dy, dz, length;
  std::int64_t key, end, mirror, ray;
};

/// The buffers of LaneFeeder (the scalar loop uses far[0]), one per worker thread, kept from
/// chunk to chunk and sweep to sweep (a chunk takes a few hundred microseconds; allocating them
/// anew, as each sweep's new worker thread did with thread-local buffers, took several percent
/// of that).
struct LaneBuffers {
  std::vector<LaneRay> rays;
  /// The near pass's queue of rays, as LaneFeeder::queueNearRays leaves it.
  std::vector<NearRay> near_rays;
  /// The rays the near pass handed on (they left the cube, or started outside it).
  std::vector<LaneRay> far_rays;
  std::vector<VoxelKey> far[kLanes];
};

}  // namespace pvgrid::detail
