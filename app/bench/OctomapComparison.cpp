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

}  // namespace pvgrid::bench
