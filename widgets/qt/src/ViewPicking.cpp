#include "pvgrid/widgets/ViewPicking.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkProp.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pvgrid/scene/vtk/LevelOfDetail.h"
#include "pvgrid/widgets/SceneView.h"

namespace pvgrid::widgets {
namespace {

/// Props a pick may skip before it gives up.
constexpr int kMaxSkippedProps = 16;

double pixelRatio(const SceneView& view) {
  return view.devicePixelRatioF() > 0.0 ? view.devicePixelRatioF() : 1.0;
}

int deviceHeight(const SceneView& view) {
  vtkRenderWindow* window = view.renderer()->GetRenderWindow();
  const int h = window ? window->GetSize()[1] : 0;
  return h > 0 ? h : static_cast<int>(std::lround(view.height() * pixelRatio(view)));
}

}  // namespace

Eigen::Vector2d displayPointOf(const SceneView& view, const QPoint& view_pixel) {
  // As QVTKInteractorAdapter: scaled to device pixels, y flipped (SetEventInformationFlipY).
  // The centre of the device pixel, where the rasteriser samples it.
  const double r = pixelRatio(view);
  return {std::floor(view_pixel.x() * r) + 0.5,
          deviceHeight(view) - std::floor(view_pixel.y() * r) - 0.5};
}

QPoint viewPixelOf(const SceneView& view, int display_x, int display_y) {
  const double r = pixelRatio(view);
  return {static_cast<int>(std::lround(display_x / r)),
          static_cast<int>(std::lround((deviceHeight(view) - 1 - display_y) / r))};
}

std::optional<Eigen::Vector3d> surfacePointAt(SceneView& view, const QPoint& view_pixel) {
  vtkRenderer* renderer = view.renderer();
  const Eigen::Vector2d d = displayPointOf(view, view_pixel);
  const int* size = renderer->GetRenderWindow()->GetSize();
  if (d.x() < 0 || d.y() < 0 || d.x() >= size[0] || d.y() >= size[1])
    return std::nullopt;
  const double z = renderer->GetZ(static_cast<int>(d.x()), static_cast<int>(d.y()));
  if (!(z < 1.0 - 1e-6))
    return std::nullopt;  // The far plane: background.
  renderer->SetDisplayPoint(d.x(), d.y(), z);
  renderer->DisplayToWorld();
  double world[4];
  renderer->GetWorldPoint(world);
  if (world[3] == 0.0)
    return std::nullopt;
  const Eigen::Vector3d p(world[0] / world[3], world[1] / world[3], world[2] / world[3]);
  // 2D props (scalar bar, text) write depth too: only points within the 3D props' bounds
  // count, with a margin of 2 % of their extent for the depth buffer's precision far away.
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  const double margin = 0.02 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-3});
  for (int axis = 0; axis < 3; ++axis) {
    if (!(p[axis] >= b[2 * axis] - margin && p[axis] <= b[2 * axis + 1] + margin))
      return std::nullopt;
  }
  return p;
}

Eigen::Vector3d viewRayAt(SceneView& view, const QPoint& view_pixel) {
  vtkRenderer* renderer = view.renderer();
  const Eigen::Vector2d d = displayPointOf(view, view_pixel);
  Eigen::Vector3d ends[2];
  for (int i = 0; i < 2; ++i) {
    renderer->SetDisplayPoint(d.x(), d.y(), i);
    renderer->DisplayToWorld();
    const double* w = renderer->GetWorldPoint();
    ends[i] = Eigen::Vector3d(w[0], w[1], w[2]) / (w[3] != 0.0 ? w[3] : 1.0);
  }
  const Eigen::Vector3d ray = ends[1] - ends[0];
  return ray.norm() > 0.0 ? Eigen::Vector3d(ray.normalized())
                          : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
}

std::optional<SurfaceHit> pickFace(SceneView& view, const QPoint& view_pixel,
                                   const std::function<bool(const SurfaceHit&)>& accept) {
  vtkRenderer* renderer = view.renderer();
  // A click arrives before the end of the drag it ends: pick the full meshes, never the coarse
  // ones a moving camera shows.
  selectCoarseDetail(*renderer, false);
  const Eigen::Vector2d d = displayPointOf(view, view_pixel);
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(1e-4);
  std::vector<vtkSmartPointer<vtkProp>> skipped;
  std::optional<SurfaceHit> found;
  for (int attempt = 0; attempt <= kMaxSkippedProps; ++attempt) {
    if (!picker->Pick(d.x(), d.y(), 0.0, renderer))
      break;
    SurfaceHit hit;
    const double* p = picker->GetPickPosition();
    const double* n = picker->GetPickNormal();
    hit.point = {p[0], p[1], p[2]};
    hit.normal = Eigen::Vector3d(n[0], n[1], n[2]);
    if (hit.normal.norm() > 0.0)
      hit.normal.normalize();
    vtkCamera* camera = renderer->GetActiveCamera();
    if (camera->GetParallelProjection()) {
      const double* dop = camera->GetDirectionOfProjection();
      hit.ray = {dop[0], dop[1], dop[2]};
    } else {
      const double* eye = camera->GetPosition();
      hit.ray = hit.point - Eigen::Vector3d(eye[0], eye[1], eye[2]);
    }
    if (hit.ray.norm() > 0.0)
      hit.ray.normalize();
    if (accept(hit)) {
      found = hit;
      break;
    }
    vtkProp* prop = picker->GetViewProp();
    if (!prop)
      break;
    skipped.emplace_back(prop);
    prop->PickableOff();
  }
  for (const auto& prop : skipped)
    prop->PickableOn();
  return found;
}

QWidget* vtkWidgetOf(SceneView& view) {
  auto* widget = view.findChild<QVTKOpenGLNativeWidget*>();
  return widget ? static_cast<QWidget*>(widget) : &view;
}

struct ClickWatcher::Private {
  QPointer<QWidget> target;
  QPoint pressed_at;
  bool pressed = false;
};

ClickWatcher::ClickWatcher(SceneView& view, QObject* parent)
    : QObject(parent), view_(&view), d_(std::make_unique<Private>()) {
  // A Qt event filter on VTK's widget, not an interactor observer: the interactor style grabs
  // the focus on a press, so a VTK observer never sees the release. The events pass on
  // unchanged, and a drag orbits the camera as usual.
  d_->target = vtkWidgetOf(view);
  d_->target->installEventFilter(this);
}

ClickWatcher::~ClickWatcher() {
  if (d_->target)
    d_->target->removeEventFilter(this);
}

bool ClickWatcher::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::MouseButtonPress && event->type() != QEvent::MouseButtonRelease)
    return false;
  if (watched != d_->target || !view_)
    return false;
  if (event->type() == QEvent::MouseButtonPress) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    d_->pressed = mouse->button() == Qt::LeftButton;
    d_->pressed_at = mouse->pos();
  } else if (event->type() == QEvent::MouseButtonRelease) {
    const auto* mouse = static_cast<QMouseEvent*>(event);
    if (d_->pressed && mouse->button() == Qt::LeftButton &&
        (mouse->pos() - d_->pressed_at).manhattanLength() <= kClickSlop) {
      emit clicked(d_->target->mapTo(view_, mouse->pos()));
    }
    d_->pressed = false;
  }
  return false;
}

}  // namespace pvgrid::widgets
