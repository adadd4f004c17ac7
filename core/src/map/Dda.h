#pragma once
/// \file Dda.h
/// Exact 3D-DDA (Amanatides & Woo) reproducing OctoMap 1.9.7's computeRayKeys cell for cell:
/// the same float direction and length, the same double tMax/tDelta, the same tie-breaking and
/// the same two stopping rules. Private to the map code.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// The cell of `p`, false when outside the grid's index range or not finite.
inline bool keyOfChecked(const Eigen::Vector3f& p, double inv_resolution, VoxelKey& key) {
  return cellIndexChecked(p.x(), inv_resolution, key.x) &&
         cellIndexChecked(p.y(), inv_resolution, key.y) &&
         cellIndexChecked(p.z(), inv_resolution, key.z);
}

/// |v| as OctoMap's Vector3::norm(): the float sum of squares, square-rooted in double.
inline double octomapNorm(const Eigen::Vector3f& v) {
  const float sq = v.x() * v.x() + v.y() * v.y() + v.z() * v.z();
  return std::sqrt(static_cast<double>(sq));
}

/// origin + normalized(end - origin) * length, with OctoMap's float arithmetic (the end of a ray
/// cut at maxrange).
inline Eigen::Vector3f cutRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                              double length) {
  Eigen::Vector3f direction = end - origin;
  const double norm = octomapNorm(direction);
  if (norm > 0) {
    const float n = static_cast<float>(norm);
    direction.x() /= n;
    direction.y() /= n;
    direction.z() /= n;
  }
  const float l = static_cast<float>(length);
  return Eigen::Vector3f(origin.x() + direction.x() * l, origin.y() + direction.y() * l,
                         origin.z() + direction.z() * l);
}

/// The state of a ray's DDA after its first (the origin's) cell, as both traversal loops (one
/// ray at a time here, four at a time in BatchTrace.cpp) start it: OctoMap's float direction and
/// length, double tMax/tDelta.
struct DdaStart {
  /// The origin's cell (the current cell).
  VoxelKey key;
  /// The end point's cell.
  VoxelKey key_end;
  /// Per axis: the ray parameter of the next cell border, its increment per cell and the step.
  double t_max[3];
  double t_delta[3];
  int step[3];
  /// The ray's length (float, as OctoMap's).
  double length;
  /// Manhattan distance from key to key_end along the steps (see traceFreeCells).
  long remaining;
};

/// Starts the DDA of origin -> end: -1 when an end is outside the grid (the ray is skipped), 0
/// when there is nothing to visit (both ends in one cell, a float length of 0, or
/// stop_distance <= 0), else 1 with
/// `s` set (the origin's cell, s.key, is the first cell to visit).
inline int startDda(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double resolution,
                    double inv_resolution, double stop_distance, DdaStart& s) {
  if (!keyOfChecked(origin, inv_resolution, s.key) ||
      !keyOfChecked(end, inv_resolution, s.key_end)) {
    return -1;
  }
  if (s.key == s.key_end || !(stop_distance > 0.0))
    return 0;

  Eigen::Vector3f direction = end - origin;
  const float length = static_cast<float>(octomapNorm(direction));
  // Ends a few float steps apart around a cell border (about 1e-20 m) lie in two cells but
  // their squared distance underflows to 0: the direction would be 0/0 and OctoMap's loop
  // would never end. Such a ray has nothing to visit.
  if (!(length > 0.0f))
    return 0;
  direction.x() /= length;
  direction.y() /= length;
  direction.z() /= length;
  for (int i = 0; i < 3; ++i) {
    const float d = direction[i];
    s.step[i] = d > 0.0f ? 1 : (d < 0.0f ? -1 : 0);
    if (s.step[i] != 0) {
      double border = cellCenterOf(s.key[i], resolution);
      border += static_cast<float>(s.step[i] * resolution * 0.5);
      s.t_max[i] = (border - static_cast<double>(origin[i])) / static_cast<double>(d);
      s.t_delta[i] = resolution / std::fabs(static_cast<double>(d));
    } else {
      s.t_max[i] = std::numeric_limits<double>::max();
      s.t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  s.length = length;
  // Every step moves one axis by one cell towards the end cell, so `remaining` (the Manhattan
  // distance left, counted down) is 0 whenever the key equals the end key: the keys are
  // compared only then (an axis that overshoots by rounding makes remaining < 0 for good, and
  // the key can never equal the end key again, as the steps are monotone).
  s.remaining = long(s.step[0]) * (long(s.key_end.x) - s.key.x) +
                long(s.step[1]) * (long(s.key_end.y) - s.key.y) +
                long(s.step[2]) * (long(s.key_end.z) - s.key.z);
  return 1;
}

/// Visits the free cells of the ray origin -> end: every cell the DDA passes, starting with the
/// origin's cell, excluding the end point's cell (nothing when both are the same cell). Cells
/// entered at a distance >= `stop_distance` from the origin are not visited (relaxed mode; pass
/// +infinity for OctoMap's behaviour). visit(const VoxelKey& key, bool new_block) is called per
/// cell; new_block is true when the cell's block differs from the previous cell's. Returns the
/// number of visited cells, or -1 when an end is outside the grid (the ray is skipped).
template <class Visit>
inline long traceFreeCells(const Eigen::Vector3f& origin, const Eigen::Vector3f& end,
                           double resolution, double inv_resolution, double stop_distance,
                           Visit&& visit) {
  DdaStart s;
  const int started = startDda(origin, end, resolution, inv_resolution, stop_distance, s);
  if (started <= 0)
    return started;
  VoxelKey key = s.key;
  const VoxelKey key_end = s.key_end;
  visit(key, true);
  long visited = 1;

  // The loop keeps everything in scalars (arrays indexed by the axis force memory round trips).
  // Tie-breaking is OctoMap's: x if strictly before y and z, else y if strictly before z, else
  // z. (A branch-free axis choice measured twice as slow: consecutive rays of a scan make the
  // choice predictable.)
  const double length_d = s.length;
  double tx = s.t_max[0], ty = s.t_max[1], tz = s.t_max[2];
  const double dx = s.t_delta[0], dy = s.t_delta[1], dz = s.t_delta[2];
  const int sx = s.step[0], sy = s.step[1], sz = s.step[2];
  const int edge_x = sx > 0 ? 0 : kBlockEdge - 1;
  const int edge_y = sy > 0 ? 0 : kBlockEdge - 1;
  const int edge_z = sz > 0 ? 0 : kBlockEdge - 1;
  constexpr int kLocal = kBlockEdge - 1;
  long remaining = s.remaining;
  const bool stops = stop_distance < std::numeric_limits<double>::infinity();
  for (;;) {
    double t_entry;
    bool new_block;
    if (tx < ty && tx < tz) {
      t_entry = tx;
      key.x += sx;
      tx += dx;
      new_block = (key.x & kLocal) == edge_x;
    } else if (!(tx < ty) && ty < tz) {
      t_entry = ty;
      key.y += sy;
      ty += dy;
      new_block = (key.y & kLocal) == edge_y;
    } else {
      t_entry = tz;
      key.z += sz;
      tz += dz;
      new_block = (key.z & kLocal) == edge_z;
    }
    if (--remaining == 0 && key == key_end)
      break;
    if (std::min(std::min(tx, ty), tz) > length_d)
      break;
    if (stops && t_entry >= stop_distance)
      break;
    visit(key, new_block);
    ++visited;
  }
  return visited;
}

}  // namespace pvgrid::detail
