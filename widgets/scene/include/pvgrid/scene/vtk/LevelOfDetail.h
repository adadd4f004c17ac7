#pragma once
/// \file LevelOfDetail.h
/// Level of detail for interactive views: a voxel layer built with VoxelLayer::level_of_detail
/// holds its full mesh and a coarse one (coarsenGrid) in one vtkLODProp3D; a view shows the
/// coarse one while its camera moves and the full one when it stops.

class vtkRenderer;

namespace pvgrid {

/// Shows the coarse (true) or the full (false) mesh of every level-of-detail prop in `renderer`.
/// Returns the number of such props (0: nothing to switch, e.g. a small map).
int selectCoarseDetail(vtkRenderer& renderer, bool coarse);

}  // namespace pvgrid
