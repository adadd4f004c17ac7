#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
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
  if (layer.flat) {
    addFaceColors(mesh, nullptr, layer.flat_color);
  } else {
    ScalarColoring coloring;
    coloring.color_map = layer.color_map;
    coloring.min = layer.range.min;
    coloring.max = layer.range.max > layer.range.min ? layer.range.max : layer.range.min + 1e-3;
    coloring.title = "p";
    addFaceColors(mesh, buildLookupTable(coloring), {});
    out.coloring = coloring;
  }
  out.props.push_back(faceActor(mesh, layer.opacity));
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
