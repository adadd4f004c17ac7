#include "pvgrid/map/RayCast.h"

#include <limits>

#include "Dda.h"

namespace pvgrid {

bool computeRayKeys(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double resolution,
                    std::vector<VoxelKey>& keys) {
  keys.clear();
  const long visited = detail::traceFreeCells(
      origin, end, resolution, 1.0 / resolution, std::numeric_limits<double>::infinity(),
      [&](const VoxelKey& key, bool) { keys.push_back(key); });
  return visited >= 0;
}

VoxelKey cellKeyOfPoint(const Eigen::Vector3f& p, double resolution) {
  const double inv = 1.0 / resolution;
  return {cellIndexOf(p.x(), inv), cellIndexOf(p.y(), inv), cellIndexOf(p.z(), inv)};
}

}  // namespace pvgrid
