#include "SessionJson.h"

#include <cmath>

#include "pvgrid/pose/PoseDegrees.h"

namespace pvgrid::cli {

RegistrationOptions registrationOptionsOf(const std::string& filter,
                                          const OccupancyOptions& occupancy) {
  RegistrationOptions options;
  options.filter = filter;
  const OccupancyOptions defaults = RegistrationOptions::defaultOccupancy();
  options.occupancy = occupancy;
  options.occupancy.spread_sigmas = defaults.spread_sigmas;
  options.validate();
  return options;
}

void addStepFields(nlohmann::ordered_json& j, const StepRecord& r) {
  const Vector6d p = poseInDegrees(r.posterior.mean);
  const Vector6d s = sigmasInDegrees(r.posterior);
  j["filter"] = r.filter;
  j["pose"] = {p[0], p[1], p[2], p[3], p[4], p[5]};
  j["pose_sigma"] = {s[0], s[1], s[2], s[3], s[4], s[5]};
  if (r.match.attempted && std::isfinite(r.match.fitness)) {
    j["match_fitness"] = r.match.fitness;
  } else {
    j["match_fitness"] = nullptr;
  }
  j["match_accepted"] = r.match.accepted;
  // Why a match was refused (not converged, inlier share, fitness, degenerate); null otherwise.
  if (r.match.reason.empty())
    j["match_reason"] = nullptr;
  else
    j["match_reason"] = r.match.reason;
  j["step_ms"] = r.timings.step_ms;
  j["conversion_ms"] = r.timings.conversion_ms;
  j["matching_ms"] = r.timings.matching_ms;
  j["fusion_ms"] = r.timings.fusion_ms;
  j["gradient_ms"] = r.timings.gradient_ms;
  j["target_ms"] = r.timings.target_ms;
  if (r.accuracy) {
    j["f1"] = r.accuracy->f1;
    j["precision"] = r.accuracy->precision;
    j["recall"] = r.accuracy->recall;
    j["iou"] = r.accuracy->iou;
  }
  if (r.pose_error) {
    j["pose_error_m"] = r.pose_error->translation_m;
    j["pose_error_deg"] = r.pose_error->rotation_deg;
  }
  if (r.reference_error) {
    j["reference_error_m"] = r.reference_error->translation_m;
    j["reference_error_deg"] = r.reference_error->rotation_deg;
  }
}

}  // namespace pvgrid::cli
