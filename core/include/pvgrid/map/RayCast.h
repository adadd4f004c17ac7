#pragma once
/// \file RayCast.h
/// Exact 3D-DDA ray casting (Amanatides & Woo) as used by the crisp integrator, reproducing
/// OctoMap 1.9.7's computeRayKeys cell for cell (the same float/double arithmetic).

#include <vector>

#include <Eigen/Core>

#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

/// The free-space cells of the segment origin -> end at `resolution`: the origin's cell first,
/// then every cell the ray passes, excluding the end point's cell (empty when both points share
/// a cell). Returns false (and empty `keys`) when a point is outside the grid's index range.
bool computeRayKeys(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, double resolution,
                    std::vector<VoxelKey>& keys);

/// The cell holding `p` at `resolution` (floor(p * (1 / resolution)), OctoMap's coordToKey).
VoxelKey cellKeyOfPoint(const Eigen::Vector3f& p, double resolution);

}  // namespace pvgrid
