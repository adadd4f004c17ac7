#pragma once
/// \file ViewGraphics.h
/// OpenGL set-up of the VTK views, done once after the QApplication exists and before the first
/// view is created: QVTKOpenGLNativeWidget's surface format, with multisampling chosen for the
/// renderer. On software OpenGL (Mesa's llvmpipe: no GPU, remote desktops, Xvfb) 8x
/// multisampling makes every frame about five times slower, so it is off there by default.

#include <QString>

#include <optional>

namespace pvgrid::widgets {

/// What setupViewGraphics() chose.
struct ViewGraphics {
  /// GL_RENDERER of the default OpenGL context ("llvmpipe (LLVM 15.0.6, 256 bits)").
  QString renderer;
  /// True when that renderer draws in software.
  bool software = false;
  /// Multisamples per pixel of the views (0: no multisampling).
  int samples = 0;
};

/// True for renderer strings of software OpenGL (llvmpipe, softpipe, swrast, SWR, "software").
bool isSoftwareRenderer(const QString& renderer);

/// Sets the default surface format of the views: multisampling (8 samples) when `antialiasing`
/// says so, else on hardware OpenGL only. Call after constructing the QApplication (Linux) and
/// before creating any SceneView.
ViewGraphics setupViewGraphics(std::optional<bool> antialiasing = std::nullopt);

}  // namespace pvgrid::widgets
