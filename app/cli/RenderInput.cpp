#include "RenderInput.h"

#include "InputMap.h"
#include "MapInput.h"
#include "SessionJson.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/pose/FilterOptions.h"
#include "pvgrid/pose/OdometryModel.h"
#include "pvgrid/registration/RegistrationSession.h"

namespace pvgrid::cli {

RenderInput loadRenderInput(const std::string& path, Progress& progress) {
  RenderInput input;
  input.path = path;
  if (isMapFile(path)) {
    input.map_file = std::make_shared<VoxelGrid>(readMapFile(path));
  } else {
    input.dataset = std::make_shared<const Dataset>(loadDataset(path, progress));
    if (input.dataset->stops.empty())
      throw InvalidArgument(path + " has no stops to render");
  }
  return input;
}

void advanceToStep(const std::shared_ptr<const Dataset>& dataset, int k, const StepSource& source,
                   StepState& state, Progress& progress) {
  if (k < 0 || static_cast<std::size_t>(k) >= dataset->stops.size())
    throw InvalidArgument("step " + std::to_string(k) + " is out of range");
  if (k <= state.step)
    return;
  if (source.filter) {
    if (!state.session) {
      state.session = std::make_shared<RegistrationSession>(dataset, source.session);
    }
    state.session->runTo(k, progress);
    state.poses.clear();
    for (int s = 0; s <= k; ++s)
      state.poses.push_back(state.session->poseOf(s));
    // The session's own grid, kept alive by the session (it is the map after step k now).
    state.map = std::shared_ptr<const VoxelGrid>(state.session, &state.session->currentMap());
    state.step = k;
    return;
  }
  if (!state.odometry_map)
    state.odometry_map = std::make_shared<VoxelGrid>(source.occupancy);
  const PoseSource poses = odometryPoseSource(*dataset);
  for (int s = state.step + 1; s <= k; ++s) {
    progress.update(static_cast<double>(s) / (k + 1), "integrating stop " + std::to_string(s));
    const auto stop = static_cast<std::size_t>(s);
    state.poses.push_back(poses(stop));
    state.odometry_map->integrate(dataset->stopCloud(stop).transformed(state.poses.back()), s);
    state.step = s;
  }
  state.map = state.odometry_map;
}

std::vector<TrajectoryStop> trajectoryOf(const Dataset& dataset, const StepState& state, int k) {
  if (!state.session)
    return odometryTrajectory(dataset, k);
  std::vector<TrajectoryStop> stops;
  for (int s = 0; s <= k && s < state.session->completedSteps(); ++s) {
    const StepRecord& record = state.session->record(s);
    TrajectoryStop entry;
    entry.prior = record.prior;
    entry.measurement = record.measurement;
    entry.posterior = record.posterior;
    stops.push_back(entry);
  }
  return stops;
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
