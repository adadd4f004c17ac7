#include "pvgrid/dataset/Dataset.h"

#include "pvgrid/Error.h"
#include "pvgrid/sweep/SweepConversion.h"

namespace pvgrid {

const char* datasetKindName(DatasetKind kind) {
  switch (kind) {
    case DatasetKind::Manifest:
      return "dataset";
    case DatasetKind::ThreeDtk:
      return "3dtk";
    case DatasetKind::Sweep:
      return "sweep";
    case DatasetKind::Cloud:
      return "cloud";
  }
  return "unknown";
}

Pose Dataset::odometryPose(std::size_t k) const {
  if (k >= stops.size())
    throw InvalidArgument("stop " + std::to_string(k) + " out of range");
  Pose pose;
  for (std::size_t i = 0; i <= k; ++i)
    pose = pose.compose(stops[i].odometry);
  return pose;
}

Cloud Dataset::stopCloud(std::size_t k) const {
  if (k >= stops.size())
    throw InvalidArgument("stop " + std::to_string(k) + " out of range");
  const Stop& stop = stops[k];
  if (const auto* sweep = std::get_if<Sweep>(&stop.data))
    return sweepToCloud(*sweep, sensor);
  return std::get<Cloud>(stop.data);
}

bool Dataset::hasTruth() const {
  if (stops.empty())
    return false;
  for (const Stop& stop : stops) {
    if (!stop.truth)
      return false;
  }
  return true;
}

}  // namespace pvgrid
