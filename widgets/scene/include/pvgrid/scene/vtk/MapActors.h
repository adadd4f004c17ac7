#pragma once
/// \file MapActors.h
/// The builders of the map layers (MapLayers.h): voxels, gradient arrows, streamlines, path
/// previews, slices and iso-surfaces, each a LayerProps. VTK types are forward-declared.

#include "pvgrid/scene/MapLayers.h"
#include "pvgrid/scene/vtk/LayerProps.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

class vtkPolyData;

namespace pvgrid {

/// The selected cells' exposed faces (merged per block; an opaque layer's rectangles may span
/// positions inside the solid) coloured by p through a lookup table over [range.min, range.max]
/// (scalar bar "p"), plus the optional free / unknown hulls (not pickable): one actor per face
/// group of buildVoxelFaceMeshes (direction, and opening for faces into pockets), skipped while
/// the camera cannot see its faces (FaceCulling.h). The faces are unlit: cell array "colors" =
/// table colour x a fixed shade per direction (+z 1, +x 0.86, -x 0.78, -y 0.72, +y 0.66, -z 0.55),
/// drawn from the point array "colors" (the same at each vertex of a quad), back faces culled.
/// items = selected cells. Throws InvalidArgument when the layer has no grid.
LayerProps buildVoxelActors(const VoxelLayer& layer, VoxelMeshStats* stats = nullptr);

/// Arrows (vtkGlyph3DMapper of an arrow source) at the samples, along their vectors, length and
/// colour by magnitude (scalar bar "|grad p|", per metre). items = arrows.
LayerProps buildArrowActors(const ArrowLayer& layer);

/// The streamlines as polylines. items = lines.
LayerProps buildStreamlineActors(const StreamlineLayer& layer);

/// The path as a thick polyline with a green start and a red goal sphere. items = points.
/// `scene_extent` (metres) sizes the markers when the layer gives no radius.
LayerProps buildPathActors(const PathLayer& layer, double scene_extent);

/// The slice as a texture on a quad covering its pixels (pixel (0, 0) at the quad's corner
/// origin - pixel_size (u + v) / 2), coloured through the map over [0, 1] (scalar bar "p");
/// unknown pixels transparent or grey. items = pixels.
LayerProps buildSliceActors(const SliceLayer& layer);

/// The quad's poly data of a slice (4 points, texture coordinates): for tests and exports.
vtkSmartPointer<vtkPolyData> buildSliceQuad(const SliceImage& slice);

/// The iso-surface, coloured by the map at the iso value or by height. items = triangles.
LayerProps buildIsoSurfaceActors(const IsoSurfaceLayer& layer);

}  // namespace pvgrid
