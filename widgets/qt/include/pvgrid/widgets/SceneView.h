#pragma once
/// \file SceneView.h
/// A 3D view of one SceneSpec: a QVTKOpenGLNativeWidget whose renderer is filled by the same
/// SceneBuilder that `pvgrid render` uses, so the GUI shows what headless pictures show.

#include <QImage>
#include <QWidget>

#include <map>
#include <memory>
#include <string>

#include "pvgrid/scene/SceneSpec.h"

class QVTKOpenGLNativeWidget;
class vtkRenderer;
class vtkCamera;
class vtkRenderWindowInteractor;

namespace pvgrid::widgets {

/// One interactive 3D viewport.
class SceneView : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Replaces what the view shows. The camera is fitted to the data the first time and whenever
  /// `refit` is true; otherwise the user's camera stays where it is.
  void showScene(const SceneSpec& spec, bool refit = false);
  /// The scene shown now.
  const SceneSpec& scene() const { return spec_; }
  /// Draws `overlay`'s layers (a slice, gradient arrows, a trajectory...) over the scene under
  /// `name`, replacing what that name drew before; an empty spec removes it. Overlays stay when
  /// showScene() replaces the scene, and changing one never rebuilds the scene or the other
  /// overlays (so dragging a slice does not rebuild the voxel mesh). Their decorations (title,
  /// axes, scalar bar) are not drawn and the camera does not move.
  void setOverlay(const std::string& name, const SceneSpec& overlay);
  /// The overlay drawn under `name` (an empty spec when none).
  SceneSpec overlay(const std::string& name) const;
  /// Points drawn by the last showScene().
  std::size_t pointCount() const { return points_; }
  /// Moves the camera to a preset, fitted to the data.
  void setCameraPreset(CameraPreset preset);
  /// Moves the camera to `preset`, fitted to `bounds` (for example the union of two linked
  /// views' data); nothing when `bounds` is empty.
  void fitCameraTo(CameraPreset preset, const Aabb& bounds);
  /// What the camera of the current scene is fitted to: its data's bounds, with the origin when
  /// the axes are drawn (empty without data).
  Aabb dataBounds() const;
  /// Makes this view use `other`'s camera (linked cameras), or its own again with nullptr.
  void shareCamera(SceneView* other);
  /// The renderer (for scene builders and tests).
  vtkRenderer* renderer() const;
  /// The interactor (for 3D widgets such as a slice plane, and for picking).
  vtkRenderWindowInteractor* interactor() const;
  /// Renders now.
  void render();
  /// Level of detail while the camera moves (on by default): when the last still frame took
  /// longer than `budget_ms`, big voxel maps are drawn from a coarse copy (cells 4x as large)
  /// while the user orbits, pans or zooms, and in full again when the mouse is released.
  void setLevelOfDetail(bool enabled, double budget_ms = 40.0);
  /// True when level of detail is on.
  bool levelOfDetail() const { return lod_enabled_; }
  /// Starts a camera interaction (what a mouse press does): switches to the coarse detail when
  /// the last still frame was over budget. Called by the interactor; public for benchmarks.
  void beginInteraction();
  /// Ends it: back to the full detail, rendered.
  void endInteraction();
  /// True while the coarse detail is shown.
  bool showingCoarseDetail() const { return coarse_shown_; }
  /// Milliseconds the last still (full detail) frame took to render, finished.
  double lastStillFrameMs() const { return last_still_ms_; }
  /// The view's pixels as an image, `scale` times its size on screen.
  QImage grabImage(double scale = 1.0);

 signals:
  /// The camera moved through user interaction (used to re-render linked views).
  void cameraInteraction();

 protected:
  /// Fits the camera again for the new size while the user has not moved it.
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Private;
  std::unique_ptr<Private> d_;
  void addOverlayProps(const std::string& name);

  SceneSpec spec_;
  bool lod_enabled_ = true;
  double lod_budget_ms_ = 40.0;
  bool coarse_shown_ = false;
  double last_still_ms_ = 0.0;
  std::map<std::string, SceneSpec> overlays_;
  std::size_t points_ = 0;
  bool fitted_ = false;
};

}  // namespace pvgrid::widgets
