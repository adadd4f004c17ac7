// The meshes of the exports: the voxel face mesh and the iso-surface of the scene builders
// (VoxelMesh.h, IsoSurface.h), converted into VTK-free SurfaceMeshes with p per vertex.

#include <cstring>
#include <unordered_map>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/vtk/IsoSurface.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

namespace pvgrid {
namespace {

/// The polygons of `poly` (all with `face_size` vertices) as a SurfaceMesh. p comes from the
/// cell array "p" (one value per face) or else the point array "p". A vertex is shared by the
/// faces that use it with the same p only, so that colours per vertex stay exact.
SurfaceMesh surfaceMeshOf(vtkPolyData& poly, int face_size) {
  SurfaceMesh mesh;
  mesh.face_size = face_size;
  vtkCellArray* polys = poly.GetPolys();
  vtkPoints* points = poly.GetPoints();
  if (!polys || !points || polys->GetNumberOfCells() == 0)
    return mesh;
  vtkDataArray* cell_p = poly.GetCellData()->GetArray("p");
  vtkDataArray* point_p = cell_p ? nullptr : poly.GetPointData()->GetArray("p");
  if (!cell_p && !point_p)
    throw InvalidArgument("internal: the mesh has no \"p\" array");

  const vtkIdType n_faces = polys->GetNumberOfCells();
  mesh.indices.reserve(static_cast<std::size_t>(n_faces) * face_size);
  if (point_p) {  // p per point already: vertices map one to one
    const vtkIdType n_points = points->GetNumberOfPoints();
    mesh.vertices.resize(static_cast<std::size_t>(n_points));
    mesh.probability.resize(static_cast<std::size_t>(n_points));
    for (vtkIdType i = 0; i < n_points; ++i) {
      double x[3];
      points->GetPoint(i, x);
      mesh.vertices[i] = Eigen::Vector3d(x[0], x[1], x[2]).cast<float>();
      mesh.probability[i] = static_cast<float>(point_p->GetComponent(i, 0));
    }
  }
  // (point id, bits of the face's p) -> vertex of the mesh.
  std::unordered_map<std::uint64_t, std::uint32_t> shared;
  vtkNew<vtkIdList> ids;
  for (vtkIdType f = 0; f < n_faces; ++f) {
    polys->GetCellAtId(f, ids);
    if (ids->GetNumberOfIds() != face_size)
      throw InvalidArgument("internal: a mesh face has " + std::to_string(ids->GetNumberOfIds()) +
                            " vertices, expected " + std::to_string(face_size));
    for (int v = 0; v < face_size; ++v) {
      const vtkIdType id = ids->GetId(v);
      if (point_p) {
        mesh.indices.push_back(static_cast<std::uint32_t>(id));
        continue;
      }
      const float p = static_cast<float>(cell_p->GetComponent(f, 0));
      std::uint32_t bits = 0;
      std::memcpy(&bits, &p, sizeof bits);
      const std::uint64_t key = (static_cast<std::uint64_t>(id) << 32) | bits;
      const auto [it, inserted] =
          shared.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
      if (inserted) {
        double x[3];
        points->GetPoint(id, x);
        mesh.vertices.push_back(Eigen::Vector3d(x[0], x[1], x[2]).cast<float>());
        mesh.probability.push_back(p);
      }
      mesh.indices.push_back(it->second);
    }
  }
  return mesh;
}

}  // namespace

SurfaceMesh buildCellFaceMesh(const VoxelGrid& grid, const ProbabilityRange& range,
                              std::optional<double> max_z) {
  VoxelSelection selection;
  selection.range = range;
  selection.max_z = max_z;
  const vtkSmartPointer<vtkPolyData> poly = buildVoxelFaceMesh(grid, selection);
  return surfaceMeshOf(*poly, 4);
}

SurfaceMesh buildIsoSurfaceMesh(const DenseVolume& volume, double level) {
  const vtkSmartPointer<vtkPolyData> poly = buildIsoSurface(volume, level);
  SurfaceMesh mesh = surfaceMeshOf(*poly, 3);
  for (float& p : mesh.probability)  // exactly the level (flying edges interpolates it)
    p = static_cast<float>(level);
  return mesh;
}

SurfaceMesh buildIsoSurfaceMesh(const VoxelGrid& grid, double level) {
  if (!(level > 0.0 && level < 1.0))
    throw InvalidArgument("the iso value must lie strictly between 0 and 1");
  DenseExportOptions options;
  options.padding_cells = 1;
  return buildIsoSurfaceMesh(exportObservedVolume(grid, options), level);
}

}  // namespace pvgrid
