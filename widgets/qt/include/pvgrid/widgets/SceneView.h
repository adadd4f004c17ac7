#pragma once
/// \file SceneView.h
/// A 3D view of one SceneSpec: a QVTKOpenGLNativeWidget whose renderer is filled by the same
/// SceneBuilder that `pvgrid render` uses, so the GUI shows what headless pictures show.

#include <QImage>
#include <QWidget>

#include <memory>

#include "pvgrid/scene/SceneSpec.h"

class QVTKOpenGLNativeWidget;
class vtkRenderer;
class vtkCamera;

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
  /// Points drawn by the last showScene().
  std::size_t pointCount() const { return points_; }
  /// Moves the camera to a preset, fitted to the data.
  void setCameraPreset(CameraPreset preset);
  /// Makes this view use `other`'s camera (linked cameras), or its own again with nullptr.
  void shareCamera(SceneView* other);
  /// The renderer (for scene builders and tests).
  vtkRenderer* renderer() const;
  /// Renders now.
  void render();
  /// The view's pixels as an image, `scale` times its size on screen.
  QImage grabImage(double scale = 1.0);

 signals:
  /// The camera moved through user interaction (used to re-render linked views).
  void cameraInteraction();

 private:
  struct Private;
  std::unique_ptr<Private> d_;
  SceneSpec spec_;
  std::size_t points_ = 0;
  bool fitted_ = false;
};

}  // namespace pvgrid::widgets
