#pragma once
/// \file OctomapComparison.h
/// Cell-by-cell comparison of a pvgrid VoxelGrid with a liboctomap OcTree built from the same rays.

#include <cstddef>

#include <octomap/OcTree.h>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::bench {

/// Counts of both maps and of the cells where they agree.
struct MapComparison {
  /// Occupied cells of pvgrid.
  std::size_t pvgrid_occupied = 0;
  /// Free (observed, not occupied) cells of pvgrid.
  std::size_t pvgrid_free = 0;
  /// Occupied leaf cells of OctoMap (pruned nodes expanded to their cells).
  std::size_t octomap_occupied = 0;
  /// Free leaf cells of OctoMap.
  std::size_t octomap_free = 0;
  /// Cells observed by both with the same state.
  std::size_t same_state = 0;
  /// Cells observed by both with bitwise identical log-odds.
  std::size_t same_log_odds = 0;
  /// Cells observed by either map.
  std::size_t union_cells = 0;
  /// same_state / union_cells (1 when both are empty).
  double agreement() const { return union_cells ? double(same_state) / double(union_cells) : 1.0; }
};

/// Compares every cell of `grid` and `tree` (same resolution). OctoMap's "occupied" is L >= 0,
/// pvgrid's is p > occupancy_threshold; they differ only at L == 0 exactly.
MapComparison compareWithOctomap(const VoxelGrid& grid, const octomap::OcTree& tree);

/// The Hit beams of `cloud` as an OctoMap point cloud (the rays OctoMap gets).
octomap::Pointcloud octomapHits(const Cloud& cloud);

/// Sets `tree`'s hit/miss/clamping probabilities to those of `options`.
void configureOctomap(octomap::OcTree& tree, const OccupancyOptions& options);

/// True when every beam of `cloud` has the same origin (one insertPointCloud call suffices).
bool sharesOneOrigin(const Cloud& cloud);

/// Integrates the Hit beams of `cloud` (its `hits`, from octomapHits) into `tree` as one scan:
/// insertPointCloud from the common origin when sharesOneOrigin, else insertPointCloud's own
/// steps with each beam's origin (computeRayKeys and coordToKeyChecked into key sets, occupied
/// cells removed from the free ones, then updateNode for free and for occupied cells).
void insertIntoOctomap(octomap::OcTree& tree, const Cloud& cloud, const octomap::Pointcloud& hits,
                       double max_range);

}  // namespace pvgrid::bench
