#pragma once
/// \file VoxelTestGrids.h
/// Small grids and selections shared by the voxel scene tests.

#include <memory>
#include <vector>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

namespace pvgrid::test {

/// A grid at 0.1 m with the given cells set to probability p.
inline std::shared_ptr<VoxelGrid> gridWith(const std::vector<VoxelKey>& keys, double p = 0.9) {
  OccupancyOptions options;
  options.resolution = 0.1;
  auto grid = std::make_shared<VoxelGrid>(options);
  for (const VoxelKey& key : keys)
    grid->setLogOdds(key, logOddsOf(p));
  return grid;
}

/// The cells of the box [lo, lo + n - 1] on every axis.
inline std::vector<VoxelKey> cube(const VoxelKey& lo, int n) {
  std::vector<VoxelKey> keys;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x)
        keys.push_back({lo.x + x, lo.y + y, lo.z + z});
    }
  }
  return keys;
}

/// A merging selection of the occupied cells, with the opaque view's options as given.
inline VoxelSelection mergedSelection(bool through_solid, bool by_opening) {
  VoxelSelection selection;
  selection.merge = true;
  selection.merge_through_solid = through_solid;
  selection.group_by_opening = by_opening;
  return selection;
}

}  // namespace pvgrid::test
