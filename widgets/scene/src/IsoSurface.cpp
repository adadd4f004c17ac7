#include "pvgrid/scene/vtk/IsoSurface.h"

#include <algorithm>

#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"

namespace pvgrid {

vtkSmartPointer<vtkImageData> denseVolumeToImage(const DenseVolume& volume) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  const Lattice& lattice = volume.lattice;
  if (lattice.isEmpty())
    return image;
  image->SetOrigin(lattice.origin.x(), lattice.origin.y(), lattice.origin.z());
  image->SetSpacing(lattice.spacing, lattice.spacing, lattice.spacing);
  image->SetDimensions(lattice.dims.x(), lattice.dims.y(), lattice.dims.z());
  const auto n = static_cast<vtkIdType>(lattice.cellCount());
  vtkNew<vtkFloatArray> p;
  p->SetName("p");
  p->SetNumberOfValues(n);
  std::copy(volume.probability.begin(), volume.probability.end(), p->GetPointer(0));
  vtkNew<vtkUnsignedCharArray> unknown;
  unknown->SetName("unknown");
  unknown->SetNumberOfValues(n);
  std::copy(volume.unknown.begin(), volume.unknown.end(), unknown->GetPointer(0));
  image->GetPointData()->SetScalars(p);
  image->GetPointData()->AddArray(unknown);
  return image;
}

vtkSmartPointer<vtkPolyData> buildIsoSurface(const DenseVolume& volume, double iso_p) {
  if (!(iso_p > 0.0 && iso_p < 1.0))
    throw InvalidArgument("the iso value must lie strictly between 0 and 1");
  const Eigen::Vector3i& dims = volume.lattice.dims;
  if (dims.minCoeff() < 2)
    return vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkImageData> image = denseVolumeToImage(volume);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "p");
  contour->SetValue(0, iso_p);
  contour->ComputeNormalsOn();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOn();
  contour->Update();
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->ShallowCopy(contour->GetOutput());
  return surface;
}

}  // namespace pvgrid
