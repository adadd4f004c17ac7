#include "RenderInput.h"

#include "InputMap.h"
#include "MapInput.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/pose/OdometryModel.h"

namespace pvgrid::cli {

RenderInput loadRenderInput(const std::string& path, Progress& progress) {
  RenderInput input;
  input.path = path;
  if (isMapFile(path)) {
    input.map_file = std::make_shared<VoxelGrid>(readMapFile(path));
  } else {
    input.dataset.emplace(loadDataset(path, progress));
    if (input.dataset->stops.empty())
      throw InvalidArgument(path + " has no stops to render");
  }
  return input;
}

void advanceToStep(const Dataset& dataset, int k, const OccupancyOptions& options, StepState& state,
                   Progress& progress) {
  if (k < 0 || static_cast<std::size_t>(k) >= dataset.stops.size())
    throw InvalidArgument("step " + std::to_string(k) + " is out of range");
  if (!state.map)
    state.map = std::make_shared<VoxelGrid>(options);
  const PoseSource poses = odometryPoseSource(dataset);
  for (int s = state.step + 1; s <= k; ++s) {
    progress.update(static_cast<double>(s) / (k + 1), "integrating stop " + std::to_string(s));
    const auto stop = static_cast<std::size_t>(s);
    state.poses.push_back(poses(stop));
    state.map->integrate(dataset.stopCloud(stop).transformed(state.poses.back()), s);
    state.step = s;
  }
}

std::vector<TrajectoryStop> odometryTrajectory(const Dataset& dataset, int k) {
  const FilterOptions filter;
  const OdometryModel model(filter);
  PoseWithCovariance estimate;
  estimate.mean = filter.initial_pose;
  estimate.covariance =
      isotropicCovariance(filter.initial_sigma_translation, filter.initial_sigma_rotation);
  std::vector<TrajectoryStop> stops;
  for (int s = 0; s <= k && static_cast<std::size_t>(s) < dataset.stops.size(); ++s) {
    const Stop& stop = dataset.stops[static_cast<std::size_t>(s)];
    estimate = model.predict(estimate, stop.odometry);
    TrajectoryStop entry;
    entry.prior = estimate;
    const std::optional<Pose>& known = stop.truth ? stop.truth : stop.reference;
    if (known) {
      PoseWithCovariance posterior;
      posterior.mean = *known;
      entry.posterior = posterior;
    }
    stops.push_back(entry);
  }
  return stops;
}

}  // namespace pvgrid::cli
