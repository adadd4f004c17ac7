#include "pvgrid/scene/vtk/LayerProps.h"

#include <cmath>

#include <vtkLookupTable.h>

namespace pvgrid {

vtkSmartPointer<vtkLookupTable> buildLookupTable(const ScalarColoring& coloring) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  const int entries = coloring.categories > 1 ? coloring.categories : 256;
  table->SetNumberOfTableValues(entries);
  const double max =
      coloring.categories > 1 ? coloring.min + coloring.categories - 1 : coloring.max;
  table->SetRange(coloring.min, max > coloring.min ? max : coloring.min + 1.0);
  for (int i = 0; i < entries; ++i) {
    const double t = entries > 1 ? static_cast<double>(i) / (entries - 1) : 0.0;
    const Rgb c = sampleColorMap(coloring.color_map, t);
    table->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  table->Build();
  return table;
}

Aabb aabbFromBounds(const double bounds[6]) {
  Aabb box;
  if (!(bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5]))
    return box;
  if (!std::isfinite(bounds[0]) || !std::isfinite(bounds[1]))
    return box;
  box.extend(Eigen::Vector3d(bounds[0], bounds[2], bounds[4]));
  box.extend(Eigen::Vector3d(bounds[1], bounds[3], bounds[5]));
  return box;
}

}  // namespace pvgrid
