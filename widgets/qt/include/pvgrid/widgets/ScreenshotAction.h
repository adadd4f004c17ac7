#pragma once
/// \file ScreenshotAction.h
/// Screenshots of one view or of the whole window as PNG files, with a scale factor. A scale
/// above 1 renders the 3D views again at the higher resolution (vtkWindowToImageFilter with a
/// magnification: VTK draws every tile of the bigger image) instead of enlarging their pixels;
/// the window's other widgets are painted at the scale as on a high-DPI screen.

#include <QImage>
#include <QString>

class QWidget;

namespace pvgrid::widgets {

class SceneView;

/// Largest screenshot scale.
inline constexpr double kMaxScreenshotScale = 8.0;

/// `view` rendered again at `scale` (0 < scale <= kMaxScreenshotScale) times its size: rendered
/// at the next integer magnification, then reduced smoothly to round(scale x size) when the
/// scale is not an integer. A null image when the view cannot render.
QImage renderViewImage(SceneView& view, double scale = 1.0);

/// The whole of `window` at `scale`: at 1 its grab(); above, its widgets painted at the scale
/// (device pixel ratio `scale`) with every visible SceneView inside rendered again at the scale
/// (renderViewImage) in its place.
QImage renderWindowImage(QWidget& window, double scale = 1.0);

/// Saves renderWindowImage(window, scale) as a PNG (atomically; the folder is created); returns
/// an empty string or the error message naming the file.
QString saveWindowScreenshot(QWidget& window, const QString& path, double scale = 1.0);

/// Saves renderViewImage(view, scale) as a PNG; returns an empty string or the error message.
QString saveViewScreenshot(SceneView& view, const QString& path, double scale = 1.0);

}  // namespace pvgrid::widgets
