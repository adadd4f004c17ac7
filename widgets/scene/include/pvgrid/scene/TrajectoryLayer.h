#pragma once
/// \file TrajectoryLayer.h
/// The trajectory of the stops (no VTK types): positions joined by a line; at each stop the prior,
/// measurement and posterior poses as coloured spheres (prior orange, measurement blue,
/// posterior green) with the one-sigma ellipsoids of their translational covariance. Filled by
/// the registration session (per step) or, for now, by `pvgrid render` from odometry.

#include <memory>
#include <optional>
#include <vector>

#include "pvgrid/pose/PoseWithCovariance.h"
#include "pvgrid/scene/ColorMap.h"

namespace pvgrid {

/// The pose estimates of one stop; any of them may be missing.
struct TrajectoryStop {
  /// The prediction before the measurement (mu_1, Sigma_1).
  std::optional<PoseWithCovariance> prior;
  /// The scan matcher's measurement.
  std::optional<PoseWithCovariance> measurement;
  /// The fused estimate (the trajectory line joins these, else the priors).
  std::optional<PoseWithCovariance> posterior;
};

/// The stops of a trajectory with their estimates.
struct TrajectoryLayer {
  /// Stops in order; shared, never copied.
  std::shared_ptr<const std::vector<TrajectoryStop>> stops;
  /// Ellipsoid semi-axes are sigma_scale x the one-sigma lengths (sqrt of the eigenvalues of the
  /// world-frame translational 3x3 block R Sigma_tt R^T).
  double sigma_scale = 1.0;
  /// Radius of the pose spheres, metres; 0 = 1.2 % of the scene's extent (at least 2 cm).
  double marker_radius = 0.0;
  /// Opacity of the ellipsoids.
  double ellipsoid_opacity = 0.35;
  /// Draw the ellipsoids.
  bool show_ellipsoids = true;
  /// Colour of the prior (orange).
  Rgb prior_color{0.95, 0.55, 0.10};
  /// Colour of the measurement (blue).
  Rgb measurement_color{0.15, 0.40, 0.90};
  /// Colour of the posterior (green).
  Rgb posterior_color{0.15, 0.70, 0.25};
  /// Colour of the line joining the stops.
  Rgb line_color{0.25, 0.25, 0.25};
};

}  // namespace pvgrid
