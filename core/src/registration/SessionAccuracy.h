#pragma once
// Private to core/src/registration: the visible part of a ground-truth scene, G_visible: the
// true surface cells that the dataset's beams hit when cast from the true poses.

#include <vector>

#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/VoxelKey.h"

namespace pvgrid::detail {

/// The cells (floor(x / resolution), as VoxelGrid::keyOf) where the Hit beams of `robot_cloud`
/// (stop k in its robot frame), cast from `truth` against `scene` without noise, meet a true
/// surface; each hit is moved 1e-6 cell back along the beam, so a face on a cell boundary falls
/// into the cell on the side it is seen from (as voxelizeSceneSurfaces does). Sorted, unique.
std::vector<VoxelKey> visibleSurfaceCells(const Scene& scene, const Cloud& robot_cloud,
                                          const Pose& truth, double resolution);

}  // namespace pvgrid::detail
