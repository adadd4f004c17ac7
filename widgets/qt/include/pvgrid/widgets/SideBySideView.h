#pragma once
/// \file SideBySideView.h
/// The workbench's central view: stop k's raw cloud on the left, the map as it stood after step k
/// on the right, cameras linked (a toggle).

#include <QWidget>

#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid::widgets {

class SceneView;
class WorkbenchSession;

/// Two SceneViews that follow the session's current step.
class SideBySideView : public QWidget {
  Q_OBJECT
 public:
  explicit SideBySideView(WorkbenchSession& session, QWidget* parent = nullptr);

  /// The raw cloud view (left).
  SceneView& cloudView() const { return *cloud_view_; }
  /// The map view (right).
  SceneView& mapView() const { return *map_view_; }
  /// Links or unlinks the two cameras.
  void setCamerasLinked(bool linked);
  /// True when the cameras are linked.
  bool camerasLinked() const { return linked_; }
  /// Moves both cameras to a preset.
  void setCameraPreset(CameraPreset preset);
  /// The scene the left view shows for step k.
  SceneSpec cloudScene(int step) const;
  /// The scene the right view shows for step k.
  SceneSpec mapScene(int step) const;

 private:
  void showStep(int step, bool refit);

  WorkbenchSession& session_;
  SceneView* cloud_view_ = nullptr;
  SceneView* map_view_ = nullptr;
  bool linked_ = true;
};

}  // namespace pvgrid::widgets
