#pragma once
/// \file SlicePlaneWidget.h
/// The slice's plane as a VTK 3D widget (vtkImplicitPlaneWidget2) in a SceneView: drag the plane
/// to push it along its normal, the normal's arrow to rotate it, the centre ball to slide it.

#include <QObject>

#include <memory>

#include "pvgrid/analysis/Slice.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::widgets {

class SceneView;

/// An interactive plane placed on a map's bounds. Changes made through these functions show at
/// the view's next render (the caller renders once after updating the slice too).
class SlicePlaneWidget : public QObject {
  Q_OBJECT
 public:
  /// A hidden widget in `view` (its interactor and renderer, kept alive until this is destroyed,
  /// so either may be destroyed first).
  explicit SlicePlaneWidget(SceneView& view, QObject* parent = nullptr);
  ~SlicePlaneWidget() override;

  /// Places the widget on `box` (metres): its outline, its handle sizes and the box its centre
  /// stays in.
  void placeOn(const Aabb& box);
  /// Moves the widget to `plane` without emitting planeMoved. The centre ball goes to the
  /// plane's point, or to the point of the plane nearest the box's centre when the point lies
  /// outside the box.
  void setPlane(const SlicePlane& plane);
  /// The widget's plane (centre and unit normal).
  SlicePlane plane() const;
  /// Shows it and lets it take the mouse, or hides it.
  void setVisible(bool visible);
  /// True when shown.
  bool isVisible() const;
  /// Opacity of its plane (faint while the slice itself is drawn there; above 0 so that the
  /// plane can still be grabbed).
  void setPlaneOpacity(double opacity);

 signals:
  /// The user moved or rotated the plane with the mouse (while dragging, every move).
  void planeMoved(const pvgrid::SlicePlane& plane);

 private:
  struct Private;
  std::unique_ptr<Private> d_;
  Aabb box_;
};

}  // namespace pvgrid::widgets
