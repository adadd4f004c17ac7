#pragma once
/// \file SlicePanel.h
/// The slice panel: slices the current map on any plane (axis presets, an offset along the
/// normal over the map's bounds, or the plane widget dragged in the map view), draws the slice
/// over the 3D map view as an overlay (the voxel mesh is never rebuilt) and in a SliceView2D.
/// Slices are computed off the GUI thread, at most ~30 a second, the newest request winning.

#include <QWidget>

#include <memory>
#include <utility>

#include "pvgrid/analysis/Slice.h"
#include "pvgrid/sweep/Cloud.h"

class QButtonGroup;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace pvgrid {
class VoxelGrid;
}

namespace pvgrid::widgets {

class SideBySideView;
class SliceComputer;
class SlicePlaneWidget;
class SliceView2D;
class WorkbenchSession;
struct SliceResult;

/// The world axis a preset slice is normal to.
enum class SliceAxis { X, Y, Z };

/// Controls the slice of the current map and shows it in 3D and in 2D.
class SlicePanel : public QWidget {
  Q_OBJECT
 public:
  /// A panel slicing `session`'s current map, drawing over `views`' map view and into `view_2d`.
  SlicePanel(WorkbenchSession& session, SideBySideView& views, SliceView2D& view_2d,
             QWidget* parent = nullptr);
  ~SlicePanel() override;

  /// Entry point: slices on the plane through `point` with `normal` (any length > 0; a zero or
  /// non-finite normal is ignored).
  void setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  /// Entry point: the plane normal to `axis` through defaultPoint().
  void setAxisPreset(SliceAxis axis);
  /// The point that a first map's plane and the presets go through: the centre of the map's
  /// bounds, raised or lowered to the current stop's sensor height when sweeps are open and that
  /// height lies within the bounds (a horizontal slice is then the floor plan the laser sees).
  Eigen::Vector3d defaultPoint() const;
  /// Entry point: moves the plane along its normal to `metres` = normal . point (clamped to the
  /// map's bounds, offsetRange()); the point keeps its position within the plane.
  void setOffset(double metres);
  /// The plane's offset along its normal: planeNormal() . planePoint(), metres.
  double offset() const;
  /// The offsets of planes with this normal that cut the map's bounds (0, 0 without a map).
  std::pair<double, double> offsetRange() const;
  /// Draws the slice over the map view (and the plane widget), or not.
  void setShownIn3D(bool shown);
  /// True when the slice is drawn over the map view (off at first).
  bool isShownIn3D() const;
  /// Entry point: shows the plane widget in the map view, or hides it (off at first).
  void setPlaneHandleShown(bool shown);
  /// True when the plane widget is asked for (it shows while there is a map).
  bool isPlaneHandleShown() const;

  /// A point of the plane, metres.
  const Eigen::Vector3d& planePoint() const { return point_; }
  /// The plane's unit normal.
  const Eigen::Vector3d& planeNormal() const { return normal_; }
  /// The newest slice shown (nullptr without a map, or while none was computed yet).
  std::shared_ptr<const SliceImage> currentSlice() const { return slice_; }
  /// The map the current slice samples.
  std::shared_ptr<const VoxelGrid> currentMap() const { return map_; }
  /// Processes events until the requested slices are computed and shown; false on timeout.
  bool waitForSlice(int timeout_ms = 30000);
  /// The plane widget of the map view.
  SlicePlaneWidget& planeWidget() const { return *plane_widget_; }

 signals:
  /// A new slice is shown (currentSlice()).
  void sliceChanged();

 private:
  void followMap();
  void applyPlane(bool from_widget);
  void requestSlice();
  void showResult(const SliceResult& result);
  void refreshControls();
  void refreshOverlay();

  WorkbenchSession& session_;
  SideBySideView& views_;
  SliceView2D& view_2d_;
  SliceComputer* computer_ = nullptr;
  SlicePlaneWidget* plane_widget_ = nullptr;
  std::shared_ptr<const VoxelGrid> map_;
  std::shared_ptr<const SliceImage> slice_;
  Aabb bounds_;
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();
  bool has_plane_ = false;
  bool new_source_ = true;
  bool shown_in_3d_ = false;

  QButtonGroup* presets_ = nullptr;
  QSlider* slider_ = nullptr;
  QDoubleSpinBox* offset_ = nullptr;
  QCheckBox* show_3d_ = nullptr;
  QCheckBox* show_widget_ = nullptr;
  QLabel* info_ = nullptr;
};

}  // namespace pvgrid::widgets
