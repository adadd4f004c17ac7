#include "pvgrid/scene/vtk/TrajectoryActor.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

constexpr double kMinRadius = 1e-6;

vtkSmartPointer<vtkActor> unitSphereActor(vtkSphereSource* sphere, const Eigen::Matrix4d& transform,
                                          const Rgb& color, double opacity) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkNew<vtkMatrix4x4> matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c)
      matrix->SetElement(r, c, transform(r, c));
  }
  actor->SetUserMatrix(matrix);
  actor->GetProperty()->SetColor(color.r, color.g, color.b);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

}  // namespace

Ellipsoid covarianceEllipsoid(const PoseWithCovariance& pose, double scale) {
  Ellipsoid e;
  e.center = pose.mean.position;
  const Eigen::Matrix3d r = pose.mean.orientation.toRotationMatrix();
  const Eigen::Matrix3d local = pose.covariance.topLeftCorner<3, 3>();
  Eigen::Matrix3d world = r * local * r.transpose();
  world = 0.5 * (world + world.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(world);
  e.axes = solver.eigenvectors();
  if (e.axes.determinant() < 0.0)
    e.axes.col(2) = -e.axes.col(2);
  e.radii = scale * solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return e;
}

Eigen::Matrix4d ellipsoidTransform(const Ellipsoid& ellipsoid) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = ellipsoid.axes * ellipsoid.radii.cwiseMax(kMinRadius).asDiagonal();
  m.topRightCorner<3, 1>() = ellipsoid.center;
  return m;
}

LayerProps buildTrajectoryActors(const TrajectoryLayer& layer, double scene_extent) {
  if (!layer.stops)
    throw InvalidArgument("trajectory layer has no stops");
  const std::vector<TrajectoryStop>& stops = *layer.stops;
  LayerProps out;
  out.items = stops.size();

  // The line joins the best estimate of each stop.
  vtkNew<vtkPoints> points;
  for (const TrajectoryStop& stop : stops) {
    const std::optional<PoseWithCovariance>& best =
        stop.posterior ? stop.posterior : (stop.measurement ? stop.measurement : stop.prior);
    if (best) {
      const Eigen::Vector3d& p = best->mean.position;
      points->InsertNextPoint(p.x(), p.y(), p.z());
    }
    for (const auto* estimate : {&stop.prior, &stop.measurement, &stop.posterior}) {
      if (*estimate)
        out.bounds.extend((*estimate)->mean.position);
    }
  }
  const double extent = scene_extent > 0.0 ? scene_extent
                        : out.bounds.isEmpty()
                            ? 1.0
                            : std::max(0.5, (out.bounds.max - out.bounds.min).maxCoeff());
  const double radius =
      layer.marker_radius > 0.0 ? layer.marker_radius : std::max(0.02, 0.012 * extent);
  if (points->GetNumberOfPoints() >= 2) {
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(points->GetNumberOfPoints());
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
      lines->InsertCellPoint(i);
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    auto line = vtkSmartPointer<vtkActor>::New();
    line->SetMapper(mapper);
    line->GetProperty()->SetColor(layer.line_color.r, layer.line_color.g, layer.line_color.b);
    line->GetProperty()->SetLineWidth(3.0f);
    line->GetProperty()->LightingOff();
    out.props.push_back(line);
  }

  vtkNew<vtkSphereSource> sphere;  // the unit sphere every marker and ellipsoid is made from
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  // Markers of one stop often coincide (a match within millimetres of its prior): equal spheres
  // z-fought into mixed colours. The posterior's is the largest, so where they coincide its
  // green shows, and the others show where they lie apart.
  const struct {
    const std::optional<PoseWithCovariance> TrajectoryStop::*estimate;
    Rgb color;
    double marker_scale;
  } kinds[] = {{&TrajectoryStop::prior, layer.prior_color, 0.7},
               {&TrajectoryStop::measurement, layer.measurement_color, 0.85},
               {&TrajectoryStop::posterior, layer.posterior_color, 1.0}};
  for (const TrajectoryStop& stop : stops) {
    for (const auto& kind : kinds) {
      const std::optional<PoseWithCovariance>& estimate = stop.*(kind.estimate);
      if (!estimate)
        continue;
      Ellipsoid marker;
      marker.center = estimate->mean.position;
      marker.radii = Eigen::Vector3d::Constant(radius * kind.marker_scale);
      out.props.push_back(unitSphereActor(sphere, ellipsoidTransform(marker), kind.color, 1.0));
      // The markers are drawn, so the camera must take them in (one stop alone: a point).
      out.bounds.extend(marker.center - marker.radii);
      out.bounds.extend(marker.center + marker.radii);
      if (!layer.show_ellipsoids)
        continue;
      const Ellipsoid e = covarianceEllipsoid(*estimate, layer.sigma_scale);
      if (e.radii.maxCoeff() < kMinRadius)
        continue;
      out.props.push_back(
          unitSphereActor(sphere, ellipsoidTransform(e), kind.color, layer.ellipsoid_opacity));
      const Eigen::Vector3d reach = Eigen::Vector3d::Constant(e.radii.maxCoeff());
      out.bounds.extend(e.center - reach);
      out.bounds.extend(e.center + reach);
    }
  }
  return out;
}

}  // namespace pvgrid
