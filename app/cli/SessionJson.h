#pragma once
/// \file SessionJson.h
/// The registration session on the command line: `--filter` options and the per-stop JSON
/// fields of `pvgrid build --filter` and `pvgrid eval`.

#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "pvgrid/registration/RegistrationSession.h"

namespace pvgrid::cli {

/// Session options for `filter` with the grid's `occupancy` (resolution and mode of the
/// command line; relaxed unless --mode crisp was given).
RegistrationOptions registrationOptionsOf(const std::string& filter,
                                          const OccupancyOptions& occupancy);

/// Adds the session's fields of step `r` to a per-stop object: filter, pose (x, y, z metres,
/// roll, pitch, yaw degrees), pose_sigma (the same six, one sigma), match_fitness (null without
/// an accepted match), step_ms and, with ground truth, f1, precision, recall, iou, pose_error_m,
/// pose_error_deg; with a reference pose reference_error_m and reference_error_deg.
void addStepFields(nlohmann::ordered_json& j, const StepRecord& r);

}  // namespace pvgrid::cli
