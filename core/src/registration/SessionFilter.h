#pragma once
// Private to core/src/registration: the pose filters of PoseFilter.h as pure functions of the
// previous posterior, so that a session can continue from any recorded step (rerun) without
// replaying the filter. test_core_session checks them against the PoseFilter classes.

#include <optional>
#include <string>

#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/pose/PoseFilter.h"
#include "pvgrid/pose/PoseWithCovariance.h"

namespace pvgrid::detail {

/// One step of filter `name` ("rbf", "brf", "odometry", "matching") from `previous` (the
/// posterior of stop k-1, or initialEstimate(options) before stop 0): exactly what the filter
/// class's step() returns when its state is `previous`.
FilterStep filterStep(const std::string& name, const FilterOptions& options,
                      const PoseWithCovariance& previous, const Pose& commanded_motion,
                      const Pose& commanded_pose,
                      const std::optional<PoseWithCovariance>& measurement);

}  // namespace pvgrid::detail
