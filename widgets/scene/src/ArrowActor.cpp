#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {
namespace {

/// Distance between neighbouring samples of the coarse lattice (ArrowSamples::spacing), or for
/// samples made without it the smallest non-zero distance between consecutive ones (they are
/// visited in lattice order), or 0.15 m without any.
double sampleSpacing(const ArrowSamples& arrows) {
  if (arrows.spacing > 0.0)
    return arrows.spacing;
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < arrows.size(); ++i) {
    const double d = (arrows.positions[i] - arrows.positions[i - 1]).norm();
    if (d > 1e-9)
      spacing = std::min(spacing, d);
  }
  return std::isfinite(spacing) ? spacing : 0.15;
}

}  // namespace

LayerProps buildArrowActors(const ArrowLayer& layer) {
  if (!layer.arrows)
    throw InvalidArgument("arrow layer has no samples");
  const ArrowSamples& arrows = *layer.arrows;
  const auto n = static_cast<vtkIdType>(arrows.size());
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> vectors;
  vectors->SetName("vectors");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> magnitude;
  magnitude->SetName("magnitude");
  magnitude->SetNumberOfValues(n);
  double max_magnitude = 0.0;
  double min_magnitude = std::numeric_limits<double>::infinity();
  LayerProps out;
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector3d& p = arrows.positions[k];
    const Eigen::Vector3d& v = arrows.vectors[k];
    points->SetPoint(i, p.x(), p.y(), p.z());
    vectors->SetTuple3(i, v.x(), v.y(), v.z());
    magnitude->SetValue(i, static_cast<float>(arrows.magnitudes[k]));
    max_magnitude = std::max(max_magnitude, arrows.magnitudes[k]);
    min_magnitude = std::min(min_magnitude, arrows.magnitudes[k]);
    out.bounds.extend(p);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->GetPointData()->AddArray(vectors);
  poly->GetPointData()->AddArray(magnitude);
  poly->GetPointData()->SetActiveScalars("magnitude");

  const double max_length = layer.max_length > 0.0 ? layer.max_length : 1.5 * sampleSpacing(arrows);
  ScalarColoring coloring;
  coloring.color_map = layer.color_map;
  coloring.min = 0.0;
  coloring.max = max_magnitude > 0.0 ? max_magnitude : 1.0;
  coloring.title = "|grad p|";

  vtkNew<vtkArrowSource> arrow;
  arrow->SetTipResolution(12);
  arrow->SetShaftResolution(8);
  vtkNew<vtkGlyph3DMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetSourceConnection(arrow->GetOutputPort());
  mapper->SetOrientationArray("vectors");
  mapper->SetOrientationModeToDirection();
  mapper->SetScaleArray("magnitude");
  mapper->SetScaleModeToScaleByMagnitude();
  // Lengths from half of max_length (the weakest arrow) to max_length (the strongest): the
  // glyph mapper maps the range [2 min - max, max] to [0, 1]. Colour tells the magnitude;
  // arrows proportional to it would shrink the weak ones on a large map to specks.
  mapper->ClampingOn();
  const double low =
      min_magnitude < max_magnitude ? 2.0 * min_magnitude - max_magnitude : -coloring.max;
  mapper->SetRange(low, coloring.max);
  mapper->SetScaleFactor(max_length);
  mapper->SetLookupTable(buildLookupTable(coloring));
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("magnitude");
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.3);
  out.props.push_back(actor);
  out.coloring = coloring;
  out.items = arrows.size();
  if (!out.bounds.isEmpty()) {
    out.bounds.min.array() -= max_length;
    out.bounds.max.array() += max_length;
  }
  return out;
}

}  // namespace pvgrid
