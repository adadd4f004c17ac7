#include "pvgrid/scene/vtk/Camera.h"

#include <algorithm>
#include <cmath>

#include <vtkCamera.h>

namespace pvgrid {

Eigen::Vector3d viewDirection(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Top:
      return {0.0, 0.0, -1.0};
    case CameraPreset::Front:
      return {0.0, 1.0, 0.0};
    case CameraPreset::Side:
      return {-1.0, 0.0, 0.0};
    case CameraPreset::Iso:
      return Eigen::Vector3d(-1.0, 1.0, -1.0).normalized();
  }
  return {0.0, 0.0, -1.0};
}

Eigen::Vector3d viewUp(CameraPreset preset) {
  if (preset == CameraPreset::Top)
    return {0.0, 1.0, 0.0};
  const Eigen::Vector3d d = viewDirection(preset);
  // z projected perpendicular to the view direction.
  return (Eigen::Vector3d::UnitZ() - d.z() * d).normalized();
}

void fitCamera(vtkCamera& camera, CameraPreset preset, const Aabb& bounds, double aspect) {
  fitCameraAlong(camera, viewDirection(preset), viewUp(preset), bounds, aspect, false);
}

void fitCameraAlong(vtkCamera& camera, const Eigen::Vector3d& direction,
                    const Eigen::Vector3d& up_hint, const Aabb& bounds, double aspect,
                    bool parallel) {
  Aabb box = bounds;
  if (box.isEmpty()) {
    box.extend(Eigen::Vector3d(-0.5, -0.5, -0.5));
    box.extend(Eigen::Vector3d(0.5, 0.5, 0.5));
  }
  const Eigen::Vector3d d = direction.normalized();
  Eigen::Vector3d up = up_hint - up_hint.dot(d) * d;
  if (up.norm() < 1e-9)
    up = d.unitOrthogonal();
  up.normalize();
  const Eigen::Vector3d right = d.cross(up);
  const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
  // Half extents of the box seen from the camera and along the view direction.
  double half_right = 1e-6;
  double half_up = 1e-6;
  double half_depth = 1e-6;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? box.max.x() : box.min.x(),
                            (corner & 2) ? box.max.y() : box.min.y(),
                            (corner & 4) ? box.max.z() : box.min.z());
    const Eigen::Vector3d v = p - centre;
    half_right = std::max(half_right, std::abs(v.dot(right)));
    half_up = std::max(half_up, std::abs(v.dot(up)));
    half_depth = std::max(half_depth, std::abs(v.dot(d)));
  }
  constexpr double kViewAngleDeg = 30.0;
  constexpr double kMargin = 1.12;
  const double tan_half = std::tan(kViewAngleDeg * M_PI / 360.0);
  const double needed_half = std::max(half_up, half_right / std::max(aspect, 1e-3)) * kMargin;
  // The nearest face of the box must fit too: back off by its depth.
  const double distance = needed_half / tan_half + half_depth;
  const Eigen::Vector3d position = centre - distance * d;

  camera.SetParallelProjection(parallel ? 1 : 0);
  camera.SetParallelScale(needed_half);
  camera.SetViewAngle(kViewAngleDeg);
  camera.SetFocalPoint(centre.x(), centre.y(), centre.z());
  camera.SetPosition(position.x(), position.y(), position.z());
  camera.SetViewUp(up.x(), up.y(), up.z());
  camera.SetClippingRange(std::max(1e-3, distance - 2.0 * half_depth - 1.0),
                          distance + 2.0 * half_depth + 1.0);
}

}  // namespace pvgrid
