#include <algorithm>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {
namespace {

/// Appends `line` to points/lines as one polyline cell (lines of fewer than 2 points are skipped).
void addPolyline(const std::vector<Eigen::Vector3d>& line, vtkPoints* points, vtkCellArray* lines,
                 Aabb& bounds) {
  if (line.size() < 2)
    return;
  lines->InsertNextCell(static_cast<vtkIdType>(line.size()));
  for (const Eigen::Vector3d& p : line) {
    lines->InsertCellPoint(points->InsertNextPoint(p.x(), p.y(), p.z()));
    bounds.extend(p);
  }
}

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* poly, const Rgb& color, double width) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.r, color.g, color.b);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkActor> sphereActor(const Eigen::Vector3d& centre, double radius,
                                      const Rgb& color) {
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre.x(), centre.y(), centre.z());
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(20);
  sphere->SetPhiResolution(14);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.r, color.g, color.b);
  return actor;
}

}  // namespace

LayerProps buildStreamlineActors(const StreamlineLayer& layer) {
  if (!layer.lines)
    throw InvalidArgument("streamline layer has no lines");
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  LayerProps out;
  for (const Streamline& line : *layer.lines)
    addPolyline(line.points, points, lines, out.bounds);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  out.props.push_back(lineActor(poly, layer.color, layer.line_width));
  out.items = static_cast<std::size_t>(lines->GetNumberOfCells());
  return out;
}

LayerProps buildPathActors(const PathLayer& layer, double scene_extent) {
  if (!layer.path)
    throw InvalidArgument("path layer has no path");
  const PathPreview& path = *layer.path;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  LayerProps out;
  addPolyline(path.points, points, lines, out.bounds);
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  out.props.push_back(lineActor(poly, layer.color, layer.line_width));
  const double radius =
      layer.marker_radius > 0.0 ? layer.marker_radius : std::max(0.01, 0.015 * scene_extent);
  if (!path.points.empty())
    out.props.push_back(sphereActor(path.points.front(), radius, {0.10, 0.70, 0.20}));
  out.props.push_back(sphereActor(layer.goal, radius, {0.85, 0.10, 0.10}));
  out.bounds.extend(layer.goal);
  out.items = path.points.size();
  return out;
}

}  // namespace pvgrid
