#include "pvgrid/map/CellHistory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "Dda.h"
#include "Parallel.h"
#include "pvgrid/Error.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {
namespace {

/// Squared distance from `c` to the segment a -> b.
double segmentDistanceSquared(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = b - a;
  const double length_sq = d.squaredNorm();
  double t = length_sq > 0.0 ? (c - a).dot(d) / length_sq : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * d - c).squaredNorm();
}

/// The evidence of one cloud for cell `key` whose centre is `center`.
StopCellEvidence evidenceOf(const Cloud& cloud, const VoxelKey& key, const Eigen::Vector3d& center,
                            const OccupancyOptions& options) {
  StopCellEvidence e;
  const double resolution = options.resolution;
  const double inv_resolution = 1.0 / resolution;
  // A segment through the cell passes within half a diagonal (0.87 cells) of its centre; one
  // cell of margin leaves room for the DDA's float arithmetic. The box test below is the cheap
  // first cull (the segment's bounding box grown by the margin must hold the centre).
  const double near_sq = resolution * resolution;
  const Eigen::Vector3f c = center.cast<float>();
  const float margin = static_cast<float>(resolution);
  const Eigen::Vector3f box_min = c.array() - margin;
  const Eigen::Vector3f box_max = c.array() + margin;
  const double max_range = options.max_range;
  double no_return_length = options.no_return_free_length;
  if (max_range > 0.0)
    no_return_length = std::min(no_return_length, max_range);
  constexpr double kNoStop = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& origin = cloud.origins[i];
    Eigen::Vector3f end = cloud.points[i];
    if (cloud.kinds[i] == BeamKind::Hit) {
      if (max_range < 0.0 || detail::octomapNorm(end - origin) <= max_range) {
        VoxelKey end_key;
        if ((end.array() >= box_min.array()).all() && (end.array() <= box_max.array()).all() &&
            detail::keyOfChecked(end, inv_resolution, end_key) && end_key == key) {
          ++e.hit_beams;
        }
      } else {
        end = detail::cutRay(origin, end, max_range);
      }
    } else if (cloud.kinds[i] == BeamKind::NoReturn && no_return_length > 0.0) {
      end = detail::cutRay(origin, end, no_return_length);
    } else {
      continue;
    }
    if ((origin.array().min(end.array()) > box_max.array()).any() ||
        (origin.array().max(end.array()) < box_min.array()).any()) {
      continue;
    }
    if (segmentDistanceSquared(origin.cast<double>(), end.cast<double>(), center) > near_sq)
      continue;
    bool crossed = false;
    detail::traceFreeCells(origin, end, resolution, inv_resolution, kNoStop,
                           [&](const VoxelKey& cell, bool) { crossed |= cell == key; });
    if (crossed)
      ++e.crossing_beams;
  }
  e.hit = e.hit_beams > 0;
  e.crossed = e.crossing_beams > 0;
  return e;
}

}  // namespace

std::size_t CellHistory::hitStops() const {
  return static_cast<std::size_t>(
      std::count_if(stops.begin(), stops.end(), [](const StopCellEvidence& e) { return e.hit; }));
}

std::size_t CellHistory::crossingStops() const {
  return static_cast<std::size_t>(std::count_if(
      stops.begin(), stops.end(), [](const StopCellEvidence& e) { return e.crossed; }));
}

CellHistory cellHistory(const std::vector<Cloud>& clouds_in_world, const VoxelKey& key,
                        const OccupancyOptions& options) {
  options.validate();
  CellHistory history;
  history.key = key;
  const double r = options.resolution;
  const Eigen::Vector3d center(cellCenterOf(key.x, r), cellCenterOf(key.y, r),
                               cellCenterOf(key.z, r));
  for (std::size_t k = 0; k < clouds_in_world.size(); ++k) {
    StopCellEvidence e = evidenceOf(clouds_in_world[k], key, center, options);
    e.stop = static_cast<int>(k);
    history.stops.push_back(e);
  }
  return history;
}

CellHistory cellHistory(const Dataset& dataset, const std::vector<Pose>& poses, const VoxelKey& key,
                        const OccupancyOptions& options) {
  if (poses.size() != dataset.stops.size()) {
    throw InvalidArgument("cellHistory: " + std::to_string(poses.size()) + " poses for " +
                          std::to_string(dataset.stops.size()) + " stops");
  }
  // Converting the sweeps is most of the work: one stop per thread at a time.
  std::vector<Cloud> clouds(poses.size());
  const int threads = static_cast<int>(
      std::min<std::size_t>(poses.size(), std::max(1u, std::thread::hardware_concurrency())));
  detail::runParallel(threads, [&](int t) {
    for (std::size_t k = static_cast<std::size_t>(t); k < poses.size(); k += threads)
      clouds[k] = dataset.stopCloud(k).transformed(poses[k]);
  });
  return cellHistory(clouds, key, options);
}

}  // namespace pvgrid
