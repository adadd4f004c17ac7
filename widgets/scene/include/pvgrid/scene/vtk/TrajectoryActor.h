#pragma once
/// \file TrajectoryActor.h
/// The trajectory builder: the stops' line, pose spheres and covariance ellipsoids.

#include <Eigen/Core>

#include "pvgrid/scene/TrajectoryLayer.h"
#include "pvgrid/scene/vtk/LayerProps.h"

namespace pvgrid {

/// A covariance ellipsoid in the world frame.
struct Ellipsoid {
  /// Centre (the pose's position), metres.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Columns: unit principal axes (eigenvectors), right-handed.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  /// Semi-axis lengths along the columns of `axes`: scale x sqrt(eigenvalue), ascending.
  Eigen::Vector3d radii = Eigen::Vector3d::Zero();
};

/// The `scale`-sigma ellipsoid of the translational part of `pose`: the world-frame covariance
/// R Sigma_tt R^T (Sigma_tt the top-left 3x3 block of the local-perturbation covariance, R the
/// mean's rotation) decomposed into eigenvectors and sqrt(eigenvalues) (negative ones as 0).
Ellipsoid covarianceEllipsoid(const PoseWithCovariance& pose, double scale = 1.0);

/// The 4x4 transform that maps the unit sphere onto `ellipsoid`.
Eigen::Matrix4d ellipsoidTransform(const Ellipsoid& ellipsoid);

/// Line, spheres and ellipsoids of `layer` (ellipsoids whose radii are all below 1e-6 m are not
/// drawn). Without a marker radius in the layer, markers get 1.2 % of `scene_extent` (metres;
/// 0: of the trajectory's own extent), at least 2 cm. items = stops. Throws InvalidArgument when
/// the layer has no stops vector.
LayerProps buildTrajectoryActors(const TrajectoryLayer& layer, double scene_extent = 0.0);

}  // namespace pvgrid
