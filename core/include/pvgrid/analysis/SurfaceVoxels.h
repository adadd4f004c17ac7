#pragma once
/// \file SurfaceVoxels.h
/// The true surfaces of a ground-truth Scene (room inner faces, box faces) voxelized at a map
/// resolution: the set G of method.md, "Evaluation".

#include <optional>
#include <vector>

#include "pvgrid/map/VoxelKey.h"
#include "pvgrid/sim/Scene.h"

namespace pvgrid {

/// Options of voxelizeSceneSurfaces.
struct SurfaceVoxelOptions {
  /// Sampling step on each face, as a share of the resolution (0 < f <= 1): 1/4 cell makes
  /// every cell a face passes through receive at least one sample.
  double sample_fraction = 0.25;
  /// Only cells whose centre lies inside this box (closed) are kept; none = all surfaces.
  std::optional<Aabb> region;
  /// Voxelize the six inner faces of the room (walls, floor, ceiling).
  bool include_room = true;
  /// Voxelize the six faces of every box.
  bool include_boxes = true;
};

/// The cells (keys as VoxelGrid::keyOf: floor(x / resolution)) holding a sample of a true
/// surface, sorted and unique. Each face is sampled on a regular lattice of step
/// sample_fraction * resolution including its edges; every sample is moved 1e-6 cell toward the
/// side the face is seen from (into the room, out of a box) and inside the face's edges, so a face
/// lying on a cell boundary falls into the cell where the laser's hits on it land. Throws
/// InvalidArgument for a bad resolution or sample_fraction, or when more than 2^31 samples would be
/// needed.
std::vector<VoxelKey> voxelizeSceneSurfaces(const Scene& scene, double resolution,
                                            const SurfaceVoxelOptions& options = {});

}  // namespace pvgrid
