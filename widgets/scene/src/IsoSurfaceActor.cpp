#include <vtkActor.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/vtk/IsoSurface.h"
#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {

LayerProps buildIsoSurfaceActors(const IsoSurfaceLayer& layer) {
  if (!layer.volume)
    throw InvalidArgument("iso-surface layer has no volume");
  vtkSmartPointer<vtkPolyData> surface = buildIsoSurface(*layer.volume, layer.iso_p);
  LayerProps out;
  out.items = static_cast<std::size_t>(surface->GetNumberOfCells());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  if (out.items > 0)
    out.bounds = aabbFromBounds(surface->GetBounds());
  if (layer.coloring == IsoColoring::Height && out.items > 0) {
    const vtkIdType n = surface->GetNumberOfPoints();
    vtkNew<vtkFloatArray> height;
    height->SetName("height");
    height->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
      height->SetValue(i, static_cast<float>(surface->GetPoint(i)[2]));
    surface->GetPointData()->AddArray(height);
    ScalarColoring coloring;
    coloring.color_map = layer.color_map;
    coloring.min = out.bounds.min.z();
    coloring.max = out.bounds.max.z() > coloring.min ? out.bounds.max.z() : coloring.min + 1.0;
    coloring.title = "height [m]";
    mapper->SetLookupTable(buildLookupTable(coloring));
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("height");
    mapper->UseLookupTableScalarRangeOn();
    mapper->ScalarVisibilityOn();
    out.coloring = coloring;
  } else {
    mapper->ScalarVisibilityOff();
    const Rgb c = sampleColorMap(layer.color_map, layer.iso_p);
    actor->GetProperty()->SetColor(c.r, c.g, c.b);
  }
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.75);
  actor->GetProperty()->SetSpecular(0.1);
  out.props.push_back(actor);
  return out;
}

}  // namespace pvgrid
