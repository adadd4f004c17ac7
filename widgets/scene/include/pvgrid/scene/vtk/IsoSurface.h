#pragma once
/// \file IsoSurface.h
/// The iso-probability surface of a dense volume: vtkFlyingEdges3D on the volume as vtkImageData
/// (unknown cells at the prior 0.5). Used by the iso view and by `pvgrid export` (meshes,
/// volumes). VTK types are forward-declared.

#include <vtkSmartPointer.h>

class vtkImageData;
class vtkPolyData;

namespace pvgrid {

struct DenseVolume;

/// The volume as vtkImageData: origin = centre of cell (0, 0, 0), spacing = resolution,
/// dimensions = the lattice's; point data "p" (float, active scalars; unknown cells 0.5) and
/// "unknown" (unsigned char, 1 = never observed). An empty volume gives empty image data.
vtkSmartPointer<vtkImageData> denseVolumeToImage(const DenseVolume& volume);

/// The surface p = `iso_p` through `volume` (vtkFlyingEdges3D, with point normals "Normals"
/// pointing toward lower p, i.e. out of obstacles), triangles in world coordinates (metres).
/// Point data "p" holds iso_p on every point. Empty (non-null) when the volume has fewer than
/// 2 cells along an axis or the value is never crossed. Throws InvalidArgument unless
/// 0 < iso_p < 1.
vtkSmartPointer<vtkPolyData> buildIsoSurface(const DenseVolume& volume, double iso_p);

}  // namespace pvgrid
