#include "pvgrid/sim/SceneRayCaster.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pvgrid {
namespace {

/// Entry and exit of a ray through an axis-aligned box centred at the origin (slab method).
struct SlabResult {
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int axis_enter = 0;
  int axis_exit = 0;
};

bool intersectSlabs(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi, SlabResult& r) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < lo[a] || o[a] > hi[a])
        return false;
      continue;
    }
    const double inv = 1.0 / d[a];
    double t0 = (lo[a] - o[a]) * inv;
    double t1 = (hi[a] - o[a]) * inv;
    if (t0 > t1)
      std::swap(t0, t1);
    if (t0 > r.t_enter) {
      r.t_enter = t0;
      r.axis_enter = a;
    }
    if (t1 < r.t_exit) {
      r.t_exit = t1;
      r.axis_exit = a;
    }
    if (r.t_enter > r.t_exit)
      return false;
  }
  return true;
}

/// Distance of `q` to the surface of the box [-half, half].
double boxSurfaceDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& half) {
  const Eigen::Vector3d excess = q.cwiseAbs() - half;
  if ((excess.array() > 0.0).any())
    return excess.cwiseMax(0.0).norm();
  return -excess.maxCoeff();
}

/// Unit normal along `axis` pointing against direction component `d`.
Eigen::Vector3d facingNormal(int axis, double d) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  n[axis] = d > 0.0 ? -1.0 : 1.0;
  return n;
}

}  // namespace

SceneRayCaster::SceneRayCaster(const Scene& scene) : room_(scene.room) {
  boxes_.reserve(scene.boxes.size());
  for (const SceneBox& box : scene.boxes) {
    boxes_.push_back({box.center, 0.5 * box.size.cwiseAbs(), std::cos(box.yaw), std::sin(box.yaw)});
  }
  if (room_ && room_->isEmpty())
    room_.reset();
}

std::optional<RayHit> SceneRayCaster::cast(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction, double max_distance,
                                           double min_distance) const {
  RayHit best;
  best.distance = std::numeric_limits<double>::infinity();
  bool found = false;
  auto consider = [&](const SlabResult& r, int surface, const Eigen::Vector3d& d_local,
                      double cos_yaw, double sin_yaw) {
    double t = r.t_enter;
    int axis = r.axis_enter;
    if (!(t > min_distance)) {  // starting inside (or on) the box: the far face is seen
      t = r.t_exit;
      axis = r.axis_exit;
    }
    if (!(t > min_distance) || t > max_distance || t >= best.distance)
      return;
    const Eigen::Vector3d n = facingNormal(axis, d_local[axis]);
    best.distance = t;
    best.surface = surface;
    best.normal = Eigen::Vector3d(cos_yaw * n.x() - sin_yaw * n.y(),
                                  sin_yaw * n.x() + cos_yaw * n.y(), n.z());
    found = true;
  };

  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const OrientedBox& box = boxes_[b];
    // Into the box frame: rotate by -yaw about z around the centre.
    const Eigen::Vector3d p = origin - box.center;
    const Eigen::Vector3d o_local(box.cos_yaw * p.x() + box.sin_yaw * p.y(),
                                  -box.sin_yaw * p.x() + box.cos_yaw * p.y(), p.z());
    const Eigen::Vector3d d_local(box.cos_yaw * direction.x() + box.sin_yaw * direction.y(),
                                  -box.sin_yaw * direction.x() + box.cos_yaw * direction.y(),
                                  direction.z());
    SlabResult r;
    if (!intersectSlabs(o_local, d_local, -box.half, box.half, r))
      continue;
    consider(r, static_cast<int>(b), d_local, box.cos_yaw, box.sin_yaw);
  }
  if (room_) {
    SlabResult r;
    if (intersectSlabs(origin, direction, room_->min, room_->max, r)) {
      // The room is seen from inside: its walls are where the ray leaves the box.
      if (r.t_enter > min_distance) {
        // Origin outside the room: the outer side of a wall is still a surface.
        r.t_exit = r.t_enter;
        r.axis_exit = r.axis_enter;
      }
      r.t_enter = -std::numeric_limits<double>::infinity();
      consider(r, kRoomSurface, direction, 1.0, 0.0);
    }
  }
  if (!found)
    return std::nullopt;
  return best;
}

double SceneRayCaster::distanceToSurface(const Eigen::Vector3d& point) const {
  double best = std::numeric_limits<double>::infinity();
  for (const OrientedBox& box : boxes_) {
    const Eigen::Vector3d p = point - box.center;
    const Eigen::Vector3d q(box.cos_yaw * p.x() + box.sin_yaw * p.y(),
                            -box.sin_yaw * p.x() + box.cos_yaw * p.y(), p.z());
    best = std::min(best, boxSurfaceDistance(q, box.half));
  }
  if (room_) {
    const Eigen::Vector3d center = 0.5 * (room_->min + room_->max);
    const Eigen::Vector3d half = 0.5 * (room_->max - room_->min);
    best = std::min(best, boxSurfaceDistance(point - center, half));
  }
  return best;
}

}  // namespace pvgrid
