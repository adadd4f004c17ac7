#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>
#include <vtkUnsignedCharArray.h>

#include "FaceDirectionActor.h"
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
/// times the shade of its direction; and the point array "colors", each vertex the colour of
/// the quad it belongs to (the meshes of buildVoxelFaceMeshes share no vertex).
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

  vtkNew<vtkUnsignedCharArray> vertex_colors;
  vertex_colors->SetName("colors");
  vertex_colors->SetNumberOfComponents(3);
  vertex_colors->SetNumberOfTuples(mesh->GetNumberOfPoints());
  unsigned char* vertex_out = vertex_colors->GetPointer(0);
  const auto quads = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  vtkIdType quad = 0;
  for (quads->GoToFirstCell(); !quads->IsDoneWithTraversal(); quads->GoToNextCell(), ++quad) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    quads->GetCurrentCell(size, ids);
    for (vtkIdType k = 0; k < size; ++k)
      std::copy_n(out + 3 * quad, 3, vertex_out + 3 * ids[k]);
  }
  mesh->GetPointData()->AddArray(vertex_colors);
}

/// A mapper drawing a face mesh by its point array "colors": per-vertex colours, because software
/// OpenGL draws them about 15 % faster than VTK's per-primitive lookup of cell colours.
vtkSmartPointer<vtkPolyDataMapper> faceMapper(vtkPolyData* mesh) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(mesh);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("colors");
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  return mapper;
}

/// The actor of the faces of direction d: unlit, back faces culled (the mesh is closed with
/// outward faces, so culling never hides a visible face), skipped when the camera sees the
/// direction from behind. An opaque one drops VTK's `discard` of transparent fragments, which
/// would keep software OpenGL from testing depth before shading (about 8 % of a frame).
vtkSmartPointer<FaceDirectionActor> faceActor(vtkPolyData* mesh, int d, double opacity) {
  auto actor = vtkSmartPointer<FaceDirectionActor>::New();
  actor->SetMapper(faceMapper(mesh));
  actor->setDirection(d);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->BackfaceCullingOn();
  actor->GetProperty()->SetOpacity(opacity);
  if (opacity >= 1.0) {
    // The template's only `discard` (alpha <= 0), replaced before VTK fills in the template.
    actor->GetShaderProperty()->AddFragmentShaderReplacement("discard;", true, "", false);
  }
  return actor;
}

/// Colours each group of `meshes` and adds its actor to `out`.
std::vector<vtkSmartPointer<FaceDirectionActor>> faceActors(const VoxelFaceMeshes& meshes,
                                                            vtkLookupTable* table, const Rgb& flat,
                                                            double opacity, LayerProps& out) {
  std::vector<vtkSmartPointer<FaceDirectionActor>> actors;
  for (const VoxelFaceGroup& group : meshes) {
    addFaceColors(group.mesh, table, flat);
    actors.push_back(faceActor(group.mesh, group.direction, opacity));
    actors.back()->setOpening(group.opening);
    out.props.push_back(actors.back());
    out.bounds.extend(aabbFromBounds(group.mesh->GetBounds()));
  }
  return actors;
}

/// Cells 4x as large (2 levels), or 2x when that would pass the 1 m limit; 0 when neither fits.
int coarseLevels(double resolution) {
  if (resolution * 4.0 <= 1.0)
    return 2;
  return resolution * 2.0 <= 1.0 ? 1 : 0;
}

/// Gives the actors a coarse copy of the same selection: the faces of direction d to the first
/// actor of d that any camera in front of d can see (opening -1; added with an empty full mesh
/// when there is none), an empty mesh to the others (the pocket groups of the full mesh).
void addCoarseDetail(const VoxelGrid& grid, VoxelSelection selection, vtkLookupTable* table,
                     const VoxelLayer& layer,
                     std::vector<vtkSmartPointer<FaceDirectionActor>> actors, LayerProps& out) {
  const int levels = coarseLevels(grid.resolution());
  if (levels == 0)
    return;
  const VoxelGrid coarse_grid = coarsenGrid(grid, levels);
  selection.group_by_opening = false;
  const VoxelFaceMeshes coarse = buildVoxelFaceMeshes(coarse_grid, selection);
  vtkNew<vtkPolyData> empty;
  empty->SetPoints(vtkNew<vtkPoints>());
  empty->SetPolys(vtkNew<vtkCellArray>());
  for (const VoxelFaceGroup& group : coarse) {
    addFaceColors(group.mesh, table, layer.flat_color);
    const auto wide = std::find_if(actors.begin(), actors.end(), [&](const auto& actor) {
      return actor->direction() == group.direction && actor->opening() < 0 &&
             !actor->hasCoarseMapper();
    });
    if (wide != actors.end()) {
      (*wide)->setCoarseMapper(faceMapper(group.mesh));
      continue;
    }
    vtkSmartPointer<FaceDirectionActor> added = faceActor(empty, group.direction, layer.opacity);
    added->setCoarseMapper(faceMapper(group.mesh));
    actors.push_back(added);
    out.props.push_back(added);
  }
  for (const auto& actor : actors) {
    if (!actor->hasCoarseMapper())
      actor->setCoarseMapper(faceMapper(empty));
  }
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
  // An opaque layer hides its own interior, so rectangles may run through it.
  selection.merge_through_solid = layer.opacity >= 1.0;
  selection.group_by_opening = layer.opacity >= 1.0;
  VoxelMeshStats built;
  const VoxelFaceMeshes meshes = buildVoxelFaceMeshes(grid, selection, &built);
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
  const auto actors = faceActors(meshes, table, layer.flat_color, layer.opacity, out);
  if (layer.level_of_detail && built.quads >= layer.lod_min_quads)
    addCoarseDetail(grid, selection, table, layer, actors, out);

  // The translucent hulls show their inside: no rectangles through it.
  VoxelSelection hull_selection = selection;
  hull_selection.merge_through_solid = false;
  hull_selection.group_by_opening = false;
  LayerProps hulls;
  if (layer.show_free) {
    hull_selection.range = {0.0, grid.options().occupancy_threshold, false};
    faceActors(buildVoxelFaceMeshes(grid, hull_selection), nullptr, {0.55, 0.75, 0.95},
               layer.context_opacity, hulls);
  }
  if (layer.show_unknown) {
    faceActors(buildUnknownFaceMeshes(grid, hull_selection), nullptr, {0.6, 0.6, 0.6},
               layer.context_opacity, hulls);
  }
  // The hulls are context, never what a click picks (the cell pick looks through them anyway,
  // and 12 actors of them would use up its budget of skipped props).
  for (const auto& hull : hulls.props)
    hull->PickableOff();
  out.props.insert(out.props.end(), hulls.props.begin(), hulls.props.end());
  return out;
}

}  // namespace pvgrid
