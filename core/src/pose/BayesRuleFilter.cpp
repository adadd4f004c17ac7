#include "pvgrid/pose/BayesRuleFilter.h"

#include "pvgrid/Error.h"
#include "pvgrid/pose/GaussianFusion.h"

namespace pvgrid {

BayesRuleFilter::BayesRuleFilter(const FilterOptions& options) : options_(options) {
  if (!(options.brf_sigma_translation > 0.0) || !(options.brf_sigma_rotation > 0.0)) {
    throw InvalidArgument("brf prior sigmas must be > 0");
  }
}

FilterStep BayesRuleFilter::step(const Pose& commanded_motion, const Pose& commanded_pose,
                                 const std::optional<PoseWithCovariance>& measurement) {
  (void)commanded_motion;
  FilterStep result;
  result.prior.mean = commanded_pose;
  result.prior.covariance =
      isotropicCovariance(options_.brf_sigma_translation, options_.brf_sigma_rotation);
  result.posterior = result.prior;
  if (measurement) {
    const PoseFusion fusion = fusePoses(result.prior, withMeasurementFloor(*measurement, options_));
    if (options_.measurement_gate <= 0.0 ||
        fusion.mahalanobis_squared <= options_.measurement_gate) {
      result.posterior = fusion.posterior;
      result.measurement_used = true;
    }
  }
  return result;
}

}  // namespace pvgrid
