#include "pvgrid/registration/RegistrationOptions.h"

#include <algorithm>

#include "pvgrid/Error.h"
#include "pvgrid/pose/PoseFilter.h"

namespace pvgrid {

const char* matchTargetName(MatchTarget target) {
  switch (target) {
    case MatchTarget::RegisteredClouds:
      return "clouds";
    case MatchTarget::OccupiedCells:
      return "cells";
  }
  return "?";
}

void RegistrationOptions::validate() const {
  const std::vector<std::string> names = poseFilterNames();
  if (std::find(names.begin(), names.end(), filter) == names.end()) {
    throw InvalidArgument("unknown pose filter '" + filter +
                          "' (expected rbf, brf, odometry or matching)");
  }
  if (schedule.empty())
    throw InvalidArgument("registration: the matching schedule needs at least one stage");
  for (const MatchStage& stage : schedule) {
    if (!(stage.voxel_leaf_size >= 0.0) || !(stage.max_correspondence_distance > 0.0) ||
        stage.max_iterations < 1) {
      throw InvalidArgument(
          "registration: every schedule stage needs leaf >= 0, correspondence distance > 0 "
          "and at least one iteration");
    }
  }
  if (!(target_leaf_size >= 0.0))
    throw InvalidArgument("registration: target leaf size must be >= 0");
  if (!(match_max_range >= 0.0))
    throw InvalidArgument("registration: match max range must be >= 0 (0 = all)");
  if (!(max_map_sigma_pose >= 0.0))
    throw InvalidArgument("registration: max map sigma_pose must be >= 0");
  if (!(gradient_radius > 0.0))
    throw InvalidArgument("registration: gradient radius must be > 0");
  occupancy.validate();
}

}  // namespace pvgrid
