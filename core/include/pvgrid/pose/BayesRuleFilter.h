#pragma once
/// \file BayesRuleFilter.h
/// brf: single Bayes' rule filtering, the thesis's control: nothing is carried between stops.

#include "pvgrid/pose/PoseFilter.h"

namespace pvgrid {

/// Each stop: one fusion of a fixed-width prior N(commanded pose, diag(brf sigmas^2)) with z_k.
class BayesRuleFilter : public PoseFilter {
 public:
  /// The prior's width comes from options.brf_sigma_translation / brf_sigma_rotation.
  explicit BayesRuleFilter(const FilterOptions& options = {});
  /// "brf".
  std::string name() const override { return "brf"; }
  /// Nothing to forget: the filter holds no state.
  void reset() override {}
  /// Fuses the fixed prior around `commanded_pose` with z_k; `commanded_motion` is not used.
  FilterStep step(const Pose& commanded_motion, const Pose& commanded_pose,
                  const std::optional<PoseWithCovariance>& measurement) override;

 private:
  FilterOptions options_;
};

}  // namespace pvgrid
