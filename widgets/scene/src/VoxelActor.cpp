#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLODProp3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
#include "pvgrid/map/Coarsen.h"
#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {
namespace {

/// Brightness of a face by its direction (-x, +x, -y, +y, -z, +z): fixed shading instead of
/// lighting, so that top faces show the map colour exactly, the faces of a box differ, and
/// software OpenGL skips the per-pixel lighting.
constexpr double kFaceShade[6] = {0.78, 0.86, 0.72, 0.66, 0.55, 1.0};

unsigned char toByte(double channel) {
  return static_cast<unsigned char>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

/// Adds the cell array "colors" (RGB bytes): the table's colour of each face's "p" (or `flat`),
/// times the shade of its direction.
void addFaceColors(vtkPolyData* mesh, vtkLookupTable* table, const Rgb& flat) {
  vtkDataArray* p = mesh->GetCellData()->GetArray("p");
  vtkDataArray* axis = mesh->GetCellData()->GetArray("normal_axis");
  const vtkIdType n = mesh->GetNumberOfCells();
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(n);
  unsigned char* out = colors->GetPointer(0);
  for (vtkIdType i = 0; i < n; ++i) {
    double rgb[3] = {flat.r, flat.g, flat.b};
    if (table)
      table->GetColor(p->GetTuple1(i), rgb);
    const double shade = kFaceShade[static_cast<int>(axis->GetTuple1(i)) % 6];
    for (int c = 0; c < 3; ++c)
      out[3 * i + c] = toByte(rgb[c] * shade);
  }
  mesh->GetCellData()->AddArray(colors);
}

/// An actor drawing a face mesh by its "colors" array, unlit, back faces culled (the mesh is
/// closed with outward faces, so culling never hides a visible face).
vtkSmartPointer<vtkActor> faceActor(vtkPolyData* mesh, double opacity) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("colors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->BackfaceCullingOn();
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

/// Cells 4x as large (2 levels), or 2x when that would pass the 1 m limit; 0 when neither fits.
int coarseLevels(double resolution) {
  if (resolution * 4.0 <= 1.0)
    return 2;
  return resolution * 2.0 <= 1.0 ? 1 : 0;
}

/// `full` (the actor of the selected cells) together with a coarse copy of the same selection
/// in one vtkLODProp3D: level 0 the full mesh (selected), level 1 the coarse one.
vtkSmartPointer<vtkProp> withCoarseDetail(const VoxelGrid& grid, const VoxelSelection& selection,
                                          vtkLookupTable* table, const VoxelLayer& layer,
                                          vtkProp* full) {
  const int levels = coarseLevels(grid.resolution());
  if (levels == 0)
    return full;
  const VoxelGrid coarse_grid = coarsenGrid(grid, levels);
  vtkSmartPointer<vtkPolyData> coarse_mesh = buildVoxelFaceMesh(coarse_grid, selection);
  addFaceColors(coarse_mesh, table, layer.flat_color);
  vtkSmartPointer<vtkActor> coarse = faceActor(coarse_mesh, layer.opacity);
  auto* full_actor = vtkActor::SafeDownCast(full);
  auto lod = vtkSmartPointer<vtkLODProp3D>::New();
  const int full_id = lod->AddLOD(full_actor->GetMapper(), full_actor->GetProperty(), 0.0);
  const int coarse_id = lod->AddLOD(coarse->GetMapper(), coarse->GetProperty(), 0.0);
  lod->SetLODLevel(full_id, 0.0);
  lod->SetLODLevel(coarse_id, 1.0);
  lod->AutomaticLODSelectionOff();
  lod->SetSelectedLODID(full_id);
  lod->AutomaticPickLODSelectionOff();
  lod->SetSelectedPickLODID(full_id);
  return lod;
}

}  // namespace

LayerProps buildVoxelActors(const VoxelLayer& layer, VoxelMeshStats* stats) {
  if (!layer.grid)
    throw InvalidArgument("voxel layer has no grid");
  const VoxelGrid& grid = *layer.grid;
  VoxelSelection selection;
  selection.range = layer.range;
  selection.max_z = layer.max_z;
  selection.merge = true;
  VoxelMeshStats built;
  vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(grid, selection, &built);
  if (stats)
    *stats = built;

  LayerProps out;
  out.items = built.cells;
  vtkSmartPointer<vtkLookupTable> table;
  if (!layer.flat) {
    ScalarColoring coloring;
    coloring.color_map = layer.color_map;
    coloring.min = layer.range.min;
    coloring.max = layer.range.max > layer.range.min ? layer.range.max : layer.range.min + 1e-3;
    coloring.title = "p";
    table = buildLookupTable(coloring);
    out.coloring = coloring;
  }
  addFaceColors(mesh, table, layer.flat_color);
  out.props.push_back(faceActor(mesh, layer.opacity));
  if (layer.level_of_detail && built.quads >= layer.lod_min_quads)
    out.props.back() = withCoarseDetail(grid, selection, table, layer, out.props.back());
  if (built.faces > 0)
    out.bounds = aabbFromBounds(mesh->GetBounds());

  if (layer.show_free) {
    VoxelSelection free_cells = selection;
    free_cells.range = {0.0, grid.options().occupancy_threshold, false};
    vtkSmartPointer<vtkPolyData> hull = buildVoxelFaceMesh(grid, free_cells);
    addFaceColors(hull, nullptr, {0.55, 0.75, 0.95});
    out.props.push_back(faceActor(hull, layer.context_opacity));
  }
  if (layer.show_unknown) {
    vtkSmartPointer<vtkPolyData> hull = buildUnknownFaceMesh(grid, selection);
    addFaceColors(hull, nullptr, {0.6, 0.6, 0.6});
    out.props.push_back(faceActor(hull, layer.context_opacity));
  }
  return out;
}

}  // namespace pvgrid
