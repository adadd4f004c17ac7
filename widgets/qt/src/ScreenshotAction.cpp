#include "pvgrid/widgets/ScreenshotAction.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPainter>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "pvgrid/widgets/SceneView.h"

namespace pvgrid::widgets {
namespace {

bool validScale(double scale) {
  return scale > 0.0 && scale <= kMaxScreenshotScale;
}

/// The RGB image of a vtkWindowToImageFilter, top row first.
QImage toQImage(vtkImageData& data) {
  int dims[3] = {0, 0, 0};
  data.GetDimensions(dims);
  vtkDataArray* scalars = data.GetPointData()->GetScalars();
  if (dims[0] <= 0 || dims[1] <= 0 || !scalars || scalars->GetNumberOfComponents() != 3)
    return {};
  const auto* pixels = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  QImage image(dims[0], dims[1], QImage::Format_RGB888);
  for (int y = 0; y < dims[1]; ++y) {
    // VTK's rows run bottom to top.
    std::memcpy(image.scanLine(dims[1] - 1 - y), pixels + static_cast<std::size_t>(y) * dims[0] * 3,
                static_cast<std::size_t>(dims[0]) * 3);
  }
  return image;
}

QString writeImage(const QImage& image, const QString& path) {
  if (image.isNull())
    return QObject::tr("nothing to capture for '%1'").arg(path);
  const QFileInfo info(path);
  if (!info.absoluteDir().exists())
    QDir().mkpath(info.absolutePath());
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
    return QObject::tr("cannot write '%1': %2").arg(path, file.errorString());
  }
  return {};
}

}  // namespace

QImage renderViewImage(SceneView& view, double scale) {
  if (!validScale(scale))
    return {};
  view.render();
  vtkRenderWindow* window = view.renderer()->GetRenderWindow();
  if (!window)
    return {};
  const int magnification = std::max(1, static_cast<int>(std::ceil(scale - 1e-9)));
  vtkNew<vtkWindowToImageFilter> filter;
  filter->SetInput(window);
  filter->SetScale(magnification, magnification);
  filter->SetInputBufferTypeToRGB();
  filter->ReadFrontBufferOff();
  filter->ShouldRerenderOn();
  filter->Update();
  QImage image = toQImage(*filter->GetOutput());
  // The tiles moved the camera; draw the view as it was.
  view.render();
  if (!image.isNull() && magnification != scale) {
    const int* size = window->GetSize();
    const QSize target(static_cast<int>(std::lround(size[0] * scale)),
                       static_cast<int>(std::lround(size[1] * scale)));
    image = image.scaled(target, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  return image;
}

QImage renderWindowImage(QWidget& window, double scale) {
  if (!validScale(scale))
    return {};
  QApplication::processEvents();
  if (scale == 1.0)
    return window.grab().toImage();
  QPixmap pixmap(window.size() * scale);
  pixmap.setDevicePixelRatio(scale);
  pixmap.fill(Qt::white);
  window.render(&pixmap);
  QPainter painter(&pixmap);
  for (SceneView* view : window.findChildren<SceneView*>()) {
    if (!view->isVisibleTo(&window) || view->size().isEmpty())
      continue;
    QImage image = renderViewImage(*view, scale);
    if (image.isNull())
      continue;
    image.setDevicePixelRatio(scale);
    const QRect target(view->mapTo(&window, QPoint(0, 0)), view->size());
    painter.drawImage(target, image);
  }
  painter.end();
  return pixmap.toImage();
}

QString saveWindowScreenshot(QWidget& window, const QString& path, double scale) {
  if (!validScale(scale))
    return QObject::tr("screenshot scale must be in (0, %1]").arg(kMaxScreenshotScale);
  return writeImage(renderWindowImage(window, scale), path);
}

QString saveViewScreenshot(SceneView& view, const QString& path, double scale) {
  if (!validScale(scale))
    return QObject::tr("screenshot scale must be in (0, %1]").arg(kMaxScreenshotScale);
  return writeImage(renderViewImage(view, scale), path);
}

}  // namespace pvgrid::widgets
