#include "pvgrid/pose/OdometryFilter.h"

namespace pvgrid {

OdometryFilter::OdometryFilter(const FilterOptions& options)
    : options_(options), odometry_(options), state_(initialEstimate(options)) {}

void OdometryFilter::reset() {
  state_ = initialEstimate(options_);
}

FilterStep OdometryFilter::step(const Pose& commanded_motion, const Pose& commanded_pose,
                                const std::optional<PoseWithCovariance>& measurement) {
  (void)commanded_pose;
  (void)measurement;
  FilterStep result;
  result.prior = odometry_.predict(state_, commanded_motion);
  result.posterior = result.prior;
  state_ = result.posterior;
  return result;
}

}  // namespace pvgrid
