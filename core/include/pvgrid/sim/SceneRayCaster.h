#pragma once
/// \file SceneRayCaster.h
/// Exact ray casting against a Scene: the inner faces of the room (walls, floor, ceiling) and the
/// faces of upright boxes rotated by yaw about z. Also the distance of a point to the nearest
/// surface, for checking simulated points against the known geometry.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/sim/Scene.h"

namespace pvgrid {

/// The nearest surface a ray meets.
struct RayHit {
  /// Distance from the ray origin along the unit direction, metres.
  double distance = 0.0;
  /// Index of the box that was hit, or kRoomSurface for the room.
  int surface = 0;
  /// Unit normal of the face that was hit (world frame, pointing against the ray).
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

/// Surface index of the room's walls, floor and ceiling in RayHit::surface.
inline constexpr int kRoomSurface = -1;

/// Casts rays against a fixed scene. Construct once, then cast many rays (no allocation per ray).
class SceneRayCaster {
 public:
  /// Prepares the boxes and the room of `scene` (the scene is copied; it may go away).
  explicit SceneRayCaster(const Scene& scene);

  /// The nearest surface along the ray from `origin` in unit `direction` with distance in
  /// (min_distance, max_distance], or nothing.
  std::optional<RayHit> cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             double max_distance = 1e9, double min_distance = 1e-9) const;

  /// Distance of `point` to the nearest surface (box face or room face), metres.
  double distanceToSurface(const Eigen::Vector3d& point) const;

 private:
  struct OrientedBox {
    Eigen::Vector3d center;
    Eigen::Vector3d half;
    double cos_yaw;
    double sin_yaw;
  };
  std::vector<OrientedBox> boxes_;
  std::optional<Aabb> room_;
};

}  // namespace pvgrid
