#include "pvgrid/pose/MatchingFilter.h"

namespace pvgrid {

MatchingFilter::MatchingFilter(const FilterOptions& options)
    : options_(options), odometry_(options), state_(initialEstimate(options)) {}

void MatchingFilter::reset() {
  state_ = initialEstimate(options_);
}

FilterStep MatchingFilter::step(const Pose& commanded_motion, const Pose& commanded_pose,
                                const std::optional<PoseWithCovariance>& measurement) {
  (void)commanded_pose;
  FilterStep result;
  result.prior = odometry_.predict(state_, commanded_motion);
  result.posterior = result.prior;
  if (measurement) {
    result.posterior = withMeasurementFloor(*measurement, options_);
    result.measurement_used = true;
  }
  state_ = result.posterior;
  return result;
}

}  // namespace pvgrid
