#pragma once
/// \file ViewPicking.h
/// What lies under a pixel of a SceneView: the surface point (from the depth buffer, cheap
/// enough for every mouse move), the face a vtkCellPicker hits (for a click), and a watcher
/// that turns a click without drag into a signal, so picking never fights camera orbiting.

#include <QObject>
#include <QPoint>
#include <QPointer>
#include <QWidget>

#include <functional>
#include <memory>
#include <optional>

#include <Eigen/Core>

class QWidget;

namespace pvgrid::widgets {

class SceneView;

/// The pixel of the view (Qt coordinates) of VTK display coordinates; inverse of displayPointOf.
QPoint viewPixelOf(const SceneView& view, int display_x, int display_y);

/// VTK display coordinates (device pixels, origin bottom-left) of the centre of a pixel of the
/// view (Qt coordinates: logical pixels, origin top-left).
Eigen::Vector2d displayPointOf(const SceneView& view, const QPoint& view_pixel);

/// The world point drawn at `view_pixel` (the depth buffer of the last render), or none where
/// the view shows background or a 2D prop (scalar bar, title: outside the 3D props' bounds).
std::optional<Eigen::Vector3d> surfacePointAt(SceneView& view, const QPoint& view_pixel);

/// Unit direction of the view ray through `view_pixel` (from the camera into the scene).
Eigen::Vector3d viewRayAt(SceneView& view, const QPoint& view_pixel);

/// A face hit by a pick ray.
struct SurfaceHit {
  /// Where the ray meets the face, world metres.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// The face's normal (unit, towards the camera for the visible side of a voxel face).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Unit direction of the view ray (from the camera into the scene).
  Eigen::Vector3d ray = -Eigen::Vector3d::UnitZ();
};

/// The nearest face at `view_pixel` (vtkCellPicker) for which `accept` returns true: a face
/// that is rejected makes its prop unpickable for the next try (up to 16 props: overlays,
/// translucent hulls), and pickability is restored afterwards. None when nothing is accepted.
std::optional<SurfaceHit> pickFace(SceneView& view, const QPoint& view_pixel,
                                   const std::function<bool(const SurfaceHit&)>& accept);

/// VTK's widget inside `view` (where its mouse events arrive), or the view itself.
QWidget* vtkWidgetOf(SceneView& view);

/// Emits clicked() when the left button is pressed and released within a few pixels on a view
/// (a click without drag); a drag orbits the camera as usual and emits nothing.
class ClickWatcher : public QObject {
  Q_OBJECT
 public:
  /// Watches `view`'s interactor.
  explicit ClickWatcher(SceneView& view, QObject* parent = nullptr);
  ~ClickWatcher() override;
  /// Largest movement between press and release that still counts as a click, in pixels
  /// (Manhattan length).
  static constexpr int kClickSlop = 4;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 signals:
  /// A click at this pixel of the view (Qt coordinates).
  void clicked(const QPoint& view_pixel);

 private:
  struct Private;
  /// The view as a QWidget: a QPointer<SceneView> would downcast on every read, also while the
  /// view is being destroyed (the filter still sees its children's events then).
  QPointer<QWidget> view_;
  std::unique_ptr<Private> d_;
};

}  // namespace pvgrid::widgets
