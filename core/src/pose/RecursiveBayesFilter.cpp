#include "pvgrid/pose/RecursiveBayesFilter.h"

#include "pvgrid/pose/GaussianFusion.h"

namespace pvgrid {

RecursiveBayesFilter::RecursiveBayesFilter(const FilterOptions& options)
    : options_(options), odometry_(options), state_(initialEstimate(options)) {}

void RecursiveBayesFilter::reset() {
  state_ = initialEstimate(options_);
}

FilterStep RecursiveBayesFilter::step(const Pose& commanded_motion, const Pose& commanded_pose,
                                      const std::optional<PoseWithCovariance>& measurement) {
  (void)commanded_pose;
  FilterStep result;
  result.prior = odometry_.predict(state_, commanded_motion);
  result.posterior = result.prior;
  if (measurement) {
    const PoseFusion fusion = fusePoses(result.prior, withMeasurementFloor(*measurement, options_));
    if (options_.measurement_gate <= 0.0 ||
        fusion.mahalanobis_squared <= options_.measurement_gate) {
      result.posterior = fusion.posterior;
      result.measurement_used = true;
    }
  }
  state_ = result.posterior;
  return result;
}

}  // namespace pvgrid
