#include "pvgrid/scene/vtk/CloudActor.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// The scalar of beam i under `color_by`.
double scalarOf(const Cloud& cloud, std::size_t i, ColorBy color_by) {
  switch (color_by) {
    case ColorBy::Height:
      return cloud.points[i].z();
    case ColorBy::Intensity:
      return cloud.intensities[i];
    case ColorBy::Range:
      return (cloud.points[i] - cloud.origins[i]).norm();
    case ColorBy::Stop:
      return i < cloud.stop_indices.size() ? std::max(0, cloud.stop_indices[i]) : 0;
  }
  return 0.0;
}

std::string titleOf(ColorBy color_by) {
  switch (color_by) {
    case ColorBy::Height:
      return "height [m]";
    case ColorBy::Intensity:
      return "intensity";
    case ColorBy::Range:
      return "range [m]";
    case ColorBy::Stop:
      return "stop";
  }
  return "";
}

unsigned char toByte(double channel) {
  return static_cast<unsigned char>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

}  // namespace

Rgb colorOf(const ScalarColoring& coloring, double value) {
  double t = 0.0;
  if (coloring.categories > 1) {
    t = (value - coloring.min) / (coloring.categories - 1);
  } else if (coloring.max > coloring.min) {
    t = (value - coloring.min) / (coloring.max - coloring.min);
  }
  return sampleColorMap(coloring.color_map, t);
}

CloudActor buildCloudActor(const CloudLayer& layer) {
  if (!layer.cloud)
    throw InvalidArgument("cloud layer '" + layer.name + "' has no cloud");
  const Cloud& cloud = *layer.cloud;
  if (layer.color_by == ColorBy::Intensity && cloud.intensities.size() != cloud.size()) {
    throw InvalidArgument("cannot colour by intensity: the cloud has no intensities");
  }

  std::vector<std::size_t> hits;
  hits.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] == BeamKind::Hit && (!layer.max_z || cloud.points[i].z() <= *layer.max_z))
      hits.push_back(i);
  }

  CloudActor built;
  built.point_count = hits.size();
  ScalarColoring& coloring = built.coloring;
  coloring.color_map = layer.color_map;
  coloring.title = titleOf(layer.color_by);
  double lo = 0.0;
  double hi = 0.0;
  if (!hits.empty()) {
    lo = hi = scalarOf(cloud, hits.front(), layer.color_by);
    for (const std::size_t i : hits) {
      const double s = scalarOf(cloud, i, layer.color_by);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
  }
  if (layer.color_by == ColorBy::Stop) {
    lo = 0.0;
    coloring.categories = static_cast<int>(hi) + 1;
  } else if (layer.color_range) {
    lo = layer.color_range->first;
    hi = layer.color_range->second;
  }
  coloring.min = lo;
  coloring.max = hi > lo ? hi : lo + 1.0;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(hits.size()));
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName(colorByName(layer.color_by));
  scalars->SetNumberOfValues(static_cast<vtkIdType>(hits.size()));
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("colors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(static_cast<vtkIdType>(hits.size()));
  vtkNew<vtkCellArray> vertices;
  vertices->AllocateExact(static_cast<vtkIdType>(hits.size()), static_cast<vtkIdType>(hits.size()));
  for (std::size_t k = 0; k < hits.size(); ++k) {
    const std::size_t i = hits[k];
    const auto id = static_cast<vtkIdType>(k);
    points->SetPoint(id, cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z());
    const double s = scalarOf(cloud, i, layer.color_by);
    scalars->SetValue(id, static_cast<float>(s));
    const Rgb c = colorOf(coloring, s);
    const unsigned char rgb[3] = {toByte(c.r), toByte(c.g), toByte(c.b)};
    colors->SetTypedTuple(id, rgb);
    vertices->InsertNextCell(1, &id);
  }

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  poly->GetPointData()->AddArray(scalars);
  poly->GetPointData()->SetScalars(colors);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  mapper->SetScalarModeToUsePointData();

  built.actor = vtkSmartPointer<vtkActor>::New();
  built.actor->SetMapper(mapper);
  built.actor->GetProperty()->SetPointSize(static_cast<float>(layer.point_size));
  built.actor->GetProperty()->LightingOff();  // exact map colours, no shading
  return built;
}

}  // namespace pvgrid
