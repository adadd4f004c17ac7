#include "pvgrid/widgets/ViewGraphics.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkOpenGLRenderWindow.h>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>

namespace pvgrid::widgets {
namespace {

constexpr int kMultisamples = 8;

/// GL_RENDERER of a context in the default format; empty when none can be made.
QString defaultRenderer() {
  QOffscreenSurface surface;
  surface.create();
  QOpenGLContext context;
  if (!context.create() || !context.makeCurrent(&surface))
    return {};
  const auto* name = context.functions()->glGetString(GL_RENDERER);
  const QString renderer = name ? QString::fromLatin1(reinterpret_cast<const char*>(name)) : "";
  context.doneCurrent();
  return renderer;
}

}  // namespace

bool isSoftwareRenderer(const QString& renderer) {
  for (const char* word : {"llvmpipe", "softpipe", "swrast", "SWR", "software", "Software"}) {
    if (renderer.contains(QLatin1String(word)))
      return true;
  }
  return false;
}

ViewGraphics setupViewGraphics(std::optional<bool> antialiasing) {
  ViewGraphics graphics;
  graphics.renderer = defaultRenderer();
  graphics.software = isSoftwareRenderer(graphics.renderer);
  const bool smooth = antialiasing.value_or(!graphics.software);
  graphics.samples = smooth ? kMultisamples : 0;
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(graphics.samples);
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(graphics.samples);
  QSurfaceFormat::setDefaultFormat(format);
  return graphics;
}

}  // namespace pvgrid::widgets
