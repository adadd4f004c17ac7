#pragma once
/// \file ScreenshotAction.h
/// Screenshots of one view or of the whole window as PNG files, with a scale factor.

#include <QString>

class QWidget;

namespace pvgrid::widgets {

class SceneView;

/// Saves the whole of `window` (all docks and views) as a PNG; returns an empty string or the
/// error message. `scale` > 1 enlarges the image (smooth scaling).
QString saveWindowScreenshot(QWidget& window, const QString& path, double scale = 1.0);

/// Saves one 3D view's pixels as a PNG; returns an empty string or the error message.
QString saveViewScreenshot(SceneView& view, const QString& path, double scale = 1.0);

}  // namespace pvgrid::widgets
