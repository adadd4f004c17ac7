#pragma once
// Private to core/src/registration: the coarse-to-fine scan match of one stop.

#include "pvgrid/Progress.h"
#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/registration/ScanMatcher.h"
#include "pvgrid/registration/StepRecord.h"

namespace pvgrid::detail {

/// The result of the whole schedule.
struct ScheduledMatch {
  /// The final stage's result (transform = the robot's world pose, covariance R_k).
  MatchResult result;
  /// Summary for the StepRecord (iterations of all stages, poses of every iteration).
  MatchSummary summary;
};

/// Runs options.schedule: each stage matches `source` (robot frame) against `target` (world
/// frame) with its leaf, correspondence distance and iteration limit, seeded with the previous
/// stage's transform (the first with `guess`). Checks `progress` for cancellation between
/// stages.
ScheduledMatch matchWithSchedule(const Cloud& source, const Cloud& target, const Pose& guess,
                                 const RegistrationOptions& options, const Progress& progress);

class TargetAccumulator;

/// As above against the accumulator's centroids (target.cloud()), with the stage targets the
/// accumulator keeps across steps (when its leaf and every stage's are > 0; otherwise made
/// from target.cloud()).
ScheduledMatch matchWithSchedule(const Cloud& source, TargetAccumulator& target, const Pose& guess,
                                 const RegistrationOptions& options, const Progress& progress);

}  // namespace pvgrid::detail
