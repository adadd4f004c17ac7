#pragma once
/// \file MatchingFilter.h
/// matching: the measurement only; without a measurement it falls back to the prior.

#include "pvgrid/pose/OdometryModel.h"
#include "pvgrid/pose/PoseFilter.h"

namespace pvgrid {

/// Posterior = z_k (with the measurement floors) when given; otherwise the prior, which is the
/// previous estimate (+) U_k with the odometry covariance (dead reckoning from the last match).
class MatchingFilter : public PoseFilter {
 public:
  /// Starts at initialEstimate(options).
  explicit MatchingFilter(const FilterOptions& options = {});
  /// "matching".
  std::string name() const override { return "matching"; }
  /// Back to initialEstimate(options).
  void reset() override;
  /// Takes z_k as it is, or the prior when there is none.
  FilterStep step(const Pose& commanded_motion, const Pose& commanded_pose,
                  const std::optional<PoseWithCovariance>& measurement) override;

 private:
  FilterOptions options_;
  OdometryModel odometry_;
  PoseWithCovariance state_;
};

}  // namespace pvgrid
