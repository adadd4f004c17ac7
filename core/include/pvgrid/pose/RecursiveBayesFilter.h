#pragma once
/// \file RecursiveBayesFilter.h
/// rbf: the recursive Bayesian filter of method.md; the posterior of stop k is the prior of k+1.

#include "pvgrid/pose/OdometryModel.h"
#include "pvgrid/pose/PoseFilter.h"

namespace pvgrid {

/// Predicts mu_1 = mu_{k-1} (+) U_k, Sigma_1 = F Sigma_{k-1} F^T + Q(U_k) (OdometryModel::predict),
/// then fuses z_k (fusePoses); the posterior is carried over to the next stop.
class RecursiveBayesFilter : public PoseFilter {
 public:
  /// Starts at initialEstimate(options).
  explicit RecursiveBayesFilter(const FilterOptions& options = {});
  /// "rbf".
  std::string name() const override { return "rbf"; }
  /// Back to initialEstimate(options).
  void reset() override;
  /// Predict with U_k, update with z_k; `commanded_pose` is not used.
  FilterStep step(const Pose& commanded_motion, const Pose& commanded_pose,
                  const std::optional<PoseWithCovariance>& measurement) override;

 private:
  FilterOptions options_;
  OdometryModel odometry_;
  PoseWithCovariance state_;
};

}  // namespace pvgrid
