#pragma once
/// \file Camera.h
/// Camera presets and the fit of a camera to data bounds.

#include <Eigen/Core>

#include "pvgrid/scene/SceneSpec.h"

class vtkCamera;

namespace pvgrid {

/// Unit direction the camera looks along for `preset` (world frame, z up).
Eigen::Vector3d viewDirection(CameraPreset preset);
/// Unit view-up vector for `preset`.
Eigen::Vector3d viewUp(CameraPreset preset);

/// Points `camera` along `preset` at the centre of `bounds` and moves it back until the whole
/// box fits a viewport of aspect `aspect` (width / height) with a 12 % margin (room for the title
/// and the axes note). An empty box is treated as the unit cube at the origin.
void fitCamera(vtkCamera& camera, CameraPreset preset, const Aabb& bounds, double aspect);

/// As fitCamera, looking along `direction` with `up` on screen (made perpendicular to it); with
/// `parallel` an orthographic projection whose scale fits the box with the same margin.
void fitCameraAlong(vtkCamera& camera, const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                    const Aabb& bounds, double aspect, bool parallel = false);

}  // namespace pvgrid
