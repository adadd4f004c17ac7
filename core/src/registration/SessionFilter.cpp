#include "SessionFilter.h"

#include "pvgrid/Error.h"
#include "pvgrid/pose/GaussianFusion.h"
#include "pvgrid/pose/OdometryModel.h"

namespace pvgrid::detail {
namespace {

/// rbf and brf: fuse `prior` with the floored measurement unless the gate rejects it.
void fuseInto(FilterStep& step, const FilterOptions& options,
              const std::optional<PoseWithCovariance>& measurement) {
  step.posterior = step.prior;
  if (!measurement)
    return;
  const PoseFusion fusion = fusePoses(step.prior, withMeasurementFloor(*measurement, options));
  if (options.measurement_gate <= 0.0 || fusion.mahalanobis_squared <= options.measurement_gate) {
    step.posterior = fusion.posterior;
    step.measurement_used = true;
  }
}

}  // namespace

FilterStep filterStep(const std::string& name, const FilterOptions& options,
                      const PoseWithCovariance& previous, const Pose& commanded_motion,
                      const Pose& commanded_pose,
                      const std::optional<PoseWithCovariance>& measurement) {
  FilterStep step;
  if (name == "brf") {
    if (!(options.brf_sigma_translation > 0.0) || !(options.brf_sigma_rotation > 0.0))
      throw InvalidArgument("brf prior sigmas must be > 0");
    step.prior.mean = commanded_pose;
    step.prior.covariance =
        isotropicCovariance(options.brf_sigma_translation, options.brf_sigma_rotation);
    fuseInto(step, options, measurement);
    return step;
  }
  const OdometryModel odometry(options);
  step.prior = odometry.predict(previous, commanded_motion);
  step.posterior = step.prior;
  if (name == "rbf") {
    fuseInto(step, options, measurement);
  } else if (name == "matching") {
    if (measurement) {
      step.posterior = withMeasurementFloor(*measurement, options);
      step.measurement_used = true;
    }
  } else if (name != "odometry") {
    throw InvalidArgument("unknown pose filter '" + name +
                          "' (expected rbf, brf, odometry or matching)");
  }
  return step;
}

}  // namespace pvgrid::detail
