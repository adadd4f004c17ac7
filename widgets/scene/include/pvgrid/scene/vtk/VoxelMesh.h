#pragma once
/// \file VoxelMesh.h
/// The exposed-face mesh of a set of voxel cells: a face is drawn when the neighbour cell across
/// it is not in the set. Built block by block with bit masks (one 64-bit word per z layer of an
/// 8^3 block): one vtkPolyData of quads for the whole grid with vertices shared inside a block,
/// or one per face direction for the views.
/// Used by the voxel view and by `pvgrid export` (meshes). VTK types are forward-declared.

#include <cstddef>
#include <optional>
#include <vector>

#include <vtkSmartPointer.h>

#include "pvgrid/scene/SceneSpec.h"

class vtkPolyData;

namespace pvgrid {

class VoxelGrid;

/// Which cells of a grid a face mesh is made of.
struct VoxelSelection {
  /// Observed cells with p in this range (default: occupied, p in (0.5, 1]).
  ProbabilityRange range;
  /// Only cells whose centre z is at most this (metres): hides a ceiling; none = no limit.
  std::optional<double> max_z;
  /// Only cells whose centre z is at least this (metres); none = no limit.
  std::optional<double> min_z;
  /// Merge coplanar neighbouring faces of equal p inside a block into rectangles (greedy
  /// meshing): far fewer quads for the same picture, but T-junctions between rectangles. Off:
  /// one quad per exposed cell face (watertight, what exports want).
  bool merge = false;
  /// With `merge`: let a rectangle also span face positions whose cell in front is selected, so
  /// that faces around a cell standing out of a plane, or beside a wall, join. Where the face's
  /// own cell is selected too, the part lies between two selected cells; where it is not (the
  /// floor under a cell lifted by one), it lies on the front cell's exposed face, facing into
  /// that cell. Either way an opaque view that culls back faces (every voxel actor does) shows
  /// the same picture with fewer quads; the mesh is then no longer a closed surface, so it is
  /// for such drawing only, never for exports.
  bool merge_through_solid = false;
  /// For buildVoxelFaceMeshes: put the faces whose empty front cell is open on one side only (a
  /// pocket, seen only through that side; a closed cell counts as open in the face's direction)
  /// into groups of their own by that side, so that a view can skip them while its camera is
  /// not beyond that side (FaceCulling.h). For opaque drawing only: a translucent layer shows
  /// pockets through its own faces.
  bool group_by_opening = false;
};

/// Counts of a built face mesh.
struct VoxelMeshStats {
  /// Cells in the selection.
  std::size_t cells = 0;
  /// Exposed cell faces (unit squares).
  std::size_t faces = 0;
  /// Quads emitted: = faces without merging, fewer with it.
  std::size_t quads = 0;
  /// Distinct vertices (shared inside a block, repeated across block borders).
  std::size_t points = 0;
  /// Blocks holding at least one selected cell.
  std::size_t blocks = 0;
};

/// The exposed faces of the observed cells of `grid` in `selection`, as quads in world
/// coordinates (metres, float points), vertices counter-clockwise seen from outside (normals
/// point out of the selection). Cell data: "p" (float, the probability of the cell the face
/// belongs to; the active scalars) and "normal_axis" (unsigned char 0..5: -x, +x, -y, +y, -z,
/// +z). Quads are ordered block by block (grid block order), then by direction, then by slice
/// along the normal. An empty selection gives an empty (non-null) poly data. Throws InvalidArgument
/// for a range outside [0, 1] or min > max.
vtkSmartPointer<vtkPolyData> buildVoxelFaceMesh(const VoxelGrid& grid,
                                                const VoxelSelection& selection = {},
                                                VoxelMeshStats* stats = nullptr);

/// Faces of one direction that can be seen from the same places.
struct VoxelFaceGroup {
  /// 0..5: -x, +x, -y, +y, -z, +z.
  int direction = 0;
  /// -1: any face of the direction; 0..5: only faces whose empty front cell is open on that side
  /// alone (VoxelSelection::group_by_opening).
  int opening = -1;
  /// The faces, never null.
  vtkSmartPointer<vtkPolyData> mesh;
};
/// The non-empty face groups of a selection, by direction, then opening.
using VoxelFaceMeshes = std::vector<VoxelFaceGroup>;

/// The faces of buildVoxelFaceMesh split by direction (and by opening with
/// selection.group_by_opening), each quad with four vertices of its own, so that a vertex can
/// carry its quad's colour and a view can skip the groups that the camera cannot see. Quads are
/// ordered block by block, then by slice. stats counts all groups.
VoxelFaceMeshes buildVoxelFaceMeshes(const VoxelGrid& grid, const VoxelSelection& selection = {},
                                     VoxelMeshStats* stats = nullptr);

/// The exposed faces of the never-observed cells inside grid.bounds() (clipped by
/// selection.max_z / min_z; selection.range is ignored), "p" = 0.5 on every face. Throws
/// InvalidArgument when the bounds hold more than `max_cells` cells.
vtkSmartPointer<vtkPolyData> buildUnknownFaceMesh(const VoxelGrid& grid,
                                                  const VoxelSelection& selection = {},
                                                  VoxelMeshStats* stats = nullptr,
                                                  std::size_t max_cells = std::size_t(64) << 20);

/// The faces of buildUnknownFaceMesh split by direction, as buildVoxelFaceMeshes.
VoxelFaceMeshes buildUnknownFaceMeshes(const VoxelGrid& grid, const VoxelSelection& selection = {},
                                       VoxelMeshStats* stats = nullptr,
                                       std::size_t max_cells = std::size_t(64) << 20);

}  // namespace pvgrid
