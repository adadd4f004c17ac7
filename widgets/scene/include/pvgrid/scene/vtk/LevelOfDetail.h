#pragma once
/// \file LevelOfDetail.h
/// Level of detail for interactive views: each face-direction actor of a voxel layer built with
/// VoxelLayer::level_of_detail holds its full mesh and a coarse one (coarsenGrid); a view shows
/// the coarse ones while its camera moves and the full ones when it stops.

class vtkRenderer;

namespace pvgrid {

/// Shows the coarse (true) or the full (false) mesh of every level-of-detail actor in `renderer`.
/// Returns the number of such actors (0: nothing to switch, e.g. a small map).
int selectCoarseDetail(vtkRenderer& renderer, bool coarse);

}  // namespace pvgrid
