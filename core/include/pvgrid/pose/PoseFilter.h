#pragma once
/// \file PoseFilter.h
/// The interface of the pose filters of method.md (rbf, brf, odometry, matching) and the factory
/// that makes one by name.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid {

/// What a filter did at one stop.
struct FilterStep {
  /// The prior at this stop (before the measurement).
  PoseWithCovariance prior;
  /// The estimate after the measurement (equal to the prior when none was used).
  PoseWithCovariance posterior;
  /// True when z_k was given and went into the posterior.
  bool measurement_used = false;
};

/// A pose filter run stop by stop.
class PoseFilter {
 public:
  virtual ~PoseFilter() = default;
  /// The name accepted by makePoseFilter ("rbf", ...).
  virtual std::string name() const = 0;
  /// Back to the state before stop 0.
  virtual void reset() = 0;
  /// Processes stop k: `commanded_motion` U_k (from stop k-1, in its frame), `commanded_pose`
  /// the predetermined absolute pose of stop k, `measurement` z_k with R_k (absolute, e.g. a
  /// scan match against the map), if any.
  virtual FilterStep step(const Pose& commanded_motion, const Pose& commanded_pose,
                          const std::optional<PoseWithCovariance>& measurement) = 0;
};

/// The names makePoseFilter accepts, in the order the docs list them.
std::vector<std::string> poseFilterNames();

/// Makes "rbf" (RecursiveBayesFilter), "brf" (BayesRuleFilter), "odometry" (OdometryFilter) or
/// "matching" (MatchingFilter); throws InvalidArgument for any other name or invalid options.
std::unique_ptr<PoseFilter> makePoseFilter(const std::string& name,
                                           const FilterOptions& options = {});

/// z_k with the measurement floors of `options` added in quadrature to its diagonal.
PoseWithCovariance withMeasurementFloor(const PoseWithCovariance& measurement,
                                        const FilterOptions& options);

/// The initial state of the recursive filters: options.initial_pose with its sigmas.
PoseWithCovariance initialEstimate(const FilterOptions& options);

}  // namespace pvgrid
