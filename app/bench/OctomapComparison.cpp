#include "OctomapComparison.h"

#include <cstring>

namespace pvgrid::bench {

namespace {
constexpr int kOctomapKeyOffset = 32768;  // OcTree's tree_max_val at depth 16
}

MapComparison compareWithOctomap(const VoxelGrid& grid, const octomap::OcTree& tree) {
  MapComparison c;
  const CellCounts counts = grid.counts();
  c.pvgrid_occupied = counts.occupied;
  c.pvgrid_free = counts.free;
  std::size_t both = 0;
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    const float value = it->getLogOdds();
    // A pruned leaf stands for 2^(16 - depth) cells per axis.
    const int n = 1 << (depth - it.getDepth());
    const octomap::OcTreeKey first =
        tree.coordToKey(it.getCoordinate() -
                        octomap::point3d(1, 1, 1) * float((n - 1) * 0.5 * tree.getResolution()));
    for (int dz = 0; dz < n; ++dz) {
      for (int dy = 0; dy < n; ++dy) {
        for (int dx = 0; dx < n; ++dx) {
          const VoxelKey key{int(first[0]) + dx - kOctomapKeyOffset,
                             int(first[1]) + dy - kOctomapKeyOffset,
                             int(first[2]) + dz - kOctomapKeyOffset};
          (occupied ? c.octomap_occupied : c.octomap_free) += 1;
          const CellView cell = grid.cell(key);
          if (!cell.observed)
            continue;
          ++both;
          const bool pv_occupied = grid.stateOfLogOdds(cell.log_odds) == CellState::Occupied;
          if (pv_occupied == occupied)
            ++c.same_state;
          if (std::memcmp(&cell.log_odds, &value, sizeof(float)) == 0)
            ++c.same_log_odds;
        }
      }
    }
  }
  c.union_cells = c.octomap_occupied + c.octomap_free + counts.observed() - both;
  return c;
}

octomap::Pointcloud octomapHits(const Cloud& cloud) {
  octomap::Pointcloud pc;
  pc.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] != BeamKind::Hit)
      continue;
    const Eigen::Vector3f& p = cloud.points[i];
    pc.push_back(p.x(), p.y(), p.z());
  }
  return pc;
}

void configureOctomap(octomap::OcTree& tree, const OccupancyOptions& options) {
  tree.setProbHit(options.prob_hit);
  tree.setProbMiss(options.prob_miss);
  tree.setClampingThresMin(options.clamp_min);
  tree.setClampingThresMax(options.clamp_max);
  tree.setOccupancyThres(options.occupancy_threshold);
}

bool sharesOneOrigin(const Cloud& cloud) {
  for (const Eigen::Vector3f& o : cloud.origins) {
    if (o != cloud.origins.front())
      return false;
  }
  return true;
}

void insertIntoOctomap(octomap::OcTree& tree, const Cloud& cloud, const octomap::Pointcloud& hits,
                       double max_range) {
  if (cloud.empty())
    return;
  if (sharesOneOrigin(cloud)) {
    const Eigen::Vector3f& o = cloud.origins.front();
    tree.insertPointCloud(hits, octomap::point3d(o.x(), o.y(), o.z()), max_range);
    return;
  }
  // OccupancyOcTreeBase::computeUpdate (1.9.7, no bounding box) with a per-beam origin.
  octomap::KeySet free_cells;
  octomap::KeySet occupied_cells;
  octomap::KeyRay ray;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] != BeamKind::Hit)
      continue;
    const Eigen::Vector3f& o = cloud.origins[i];
    const Eigen::Vector3f& q = cloud.points[i];
    const octomap::point3d origin(o.x(), o.y(), o.z());
    const octomap::point3d p(q.x(), q.y(), q.z());
    if (max_range < 0.0 || (p - origin).norm() <= max_range) {
      if (tree.computeRayKeys(origin, p, ray))
        free_cells.insert(ray.begin(), ray.end());
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key))
        occupied_cells.insert(key);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d end = origin + direction * float(max_range);
      if (tree.computeRayKeys(origin, end, ray))
        free_cells.insert(ray.begin(), ray.end());
    }
  }
  for (auto it = free_cells.begin(); it != free_cells.end();) {
    if (occupied_cells.count(*it))
      it = free_cells.erase(it);
    else
      ++it;
  }
  for (const octomap::OcTreeKey& key : free_cells)
    tree.updateNode(key, false);
  for (const octomap::OcTreeKey& key : occupied_cells)
    tree.updateNode(key, true);
}

}  // namespace pvgrid::bench
