#pragma once
/// \file OdometryFilter.h
/// odometry: dead reckoning, the prior only; measurements are ignored.

#include "pvgrid/pose/OdometryModel.h"
#include "pvgrid/pose/PoseFilter.h"

namespace pvgrid {

/// Composes U_k onto the previous estimate and grows the covariance by Q(U_k); never updates.
class OdometryFilter : public PoseFilter {
 public:
  /// Starts at initialEstimate(options).
  explicit OdometryFilter(const FilterOptions& options = {});
  /// "odometry".
  std::string name() const override { return "odometry"; }
  /// Back to initialEstimate(options).
  void reset() override;
  /// Prediction only; posterior == prior, measurement_used is false.
  FilterStep step(const Pose& commanded_motion, const Pose& commanded_pose,
                  const std::optional<PoseWithCovariance>& measurement) override;

 private:
  FilterOptions options_;
  OdometryModel odometry_;
  PoseWithCovariance state_;
};

}  // namespace pvgrid
