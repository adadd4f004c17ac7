#include "pvgrid/pose/PoseFilter.h"

#include "pvgrid/Error.h"
#include "pvgrid/pose/BayesRuleFilter.h"
#include "pvgrid/pose/MatchingFilter.h"
#include "pvgrid/pose/OdometryFilter.h"
#include "pvgrid/pose/RecursiveBayesFilter.h"

namespace pvgrid {

std::vector<std::string> poseFilterNames() {
  return {"rbf", "brf", "odometry", "matching"};
}

std::unique_ptr<PoseFilter> makePoseFilter(const std::string& name, const FilterOptions& options) {
  if (name == "rbf")
    return std::make_unique<RecursiveBayesFilter>(options);
  if (name == "brf")
    return std::make_unique<BayesRuleFilter>(options);
  if (name == "odometry")
    return std::make_unique<OdometryFilter>(options);
  if (name == "matching")
    return std::make_unique<MatchingFilter>(options);
  throw InvalidArgument("unknown pose filter '" + name +
                        "' (expected rbf, brf, odometry or matching)");
}

PoseWithCovariance withMeasurementFloor(const PoseWithCovariance& measurement,
                                        const FilterOptions& options) {
  PoseWithCovariance floored = measurement;
  floored.covariance += isotropicCovariance(options.measurement_floor_translation,
                                            options.measurement_floor_rotation);
  return floored;
}

PoseWithCovariance initialEstimate(const FilterOptions& options) {
  PoseWithCovariance estimate;
  estimate.mean = options.initial_pose;
  estimate.covariance =
      isotropicCovariance(options.initial_sigma_translation, options.initial_sigma_rotation);
  return estimate;
}

}  // namespace pvgrid
