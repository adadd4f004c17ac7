#include "SessionAccuracy.h"

#include <algorithm>

#include "pvgrid/sim/SceneRayCaster.h"

namespace pvgrid::detail {

std::vector<VoxelKey> visibleSurfaceCells(const Scene& scene, const Cloud& robot_cloud,
                                          const Pose& truth, double resolution) {
  const SceneRayCaster caster(scene);
  const double inv = 1.0 / resolution;
  std::vector<VoxelKey> cells;
  cells.reserve(robot_cloud.size() / 4);
  for (std::size_t i = 0; i < robot_cloud.size(); ++i) {
    if (robot_cloud.kinds[i] != BeamKind::Hit)
      continue;
    const Eigen::Vector3d origin = truth.transformPoint(robot_cloud.origins[i].cast<double>());
    const Eigen::Vector3d end = truth.transformPoint(robot_cloud.points[i].cast<double>());
    const Eigen::Vector3d d = end - origin;
    const double length = d.norm();
    if (!(length > 0.0))
      continue;
    const Eigen::Vector3d direction = d / length;
    const auto hit = caster.cast(origin, direction, 2.0 * length + 1.0);
    if (!hit)
      continue;
    const Eigen::Vector3d p = origin + direction * (hit->distance - 1e-6 * resolution);
    cells.push_back({cellIndexOf(p.x(), inv), cellIndexOf(p.y(), inv), cellIndexOf(p.z(), inv)});
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

}  // namespace pvgrid::detail
