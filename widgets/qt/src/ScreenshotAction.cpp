#include "pvgrid/widgets/ScreenshotAction.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QPainter>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <utility>
#include <vector>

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

/// While it lives, the text, point sizes and line widths of every prop of `window` are
/// `factor` times larger, and every camera's window centre too: the tiles of a magnified
/// screenshot draw the view as a screen `factor` times denser would, not with 1x text and
/// 1-pixel points over a bigger picture, nor shifted.
class MagnifiedDecorations {
 public:
  MagnifiedDecorations(vtkRenderWindow& window, int factor) {
    if (factor <= 1)
      return;
    vtkRendererCollection* renderers = window.GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* renderer = renderers->GetNextItem()) {
      // VTK's tiles add their own offsets to the camera's window centre without magnifying it,
      // so a view shifted off-axis (room for the scalar bar) came out shifted by (factor - 1)
      // times its offset: magnify it here.
      vtkCamera* camera = renderer->GetActiveCamera();
      if (camera && seen_.insert(camera).second) {
        double center[2];
        camera->GetWindowCenter(center);
        cameras_.push_back({camera, center[0], center[1]});
        camera->SetWindowCenter(center[0] * factor, center[1] * factor);
      }
      vtkPropCollection* props = renderer->GetViewProps();
      props->InitTraversal();
      while (vtkProp* prop = props->GetNextProp()) {
        if (auto* text = vtkTextActor::SafeDownCast(prop)) {
          scale(text->GetTextProperty(), factor);
        } else if (auto* bar = vtkScalarBarActor::SafeDownCast(prop)) {
          scale(bar->GetTitleTextProperty(), factor);
          scale(bar->GetLabelTextProperty(), factor);
          widths_.push_back({bar, bar->GetVerticalTitleSeparation()});
          bar->SetVerticalTitleSeparation(bar->GetVerticalTitleSeparation() * factor);
        } else if (auto* actor = vtkActor::SafeDownCast(prop)) {
          vtkProperty* property = actor->GetProperty();
          if (!seen_.insert(property).second)
            continue;  // shared by another actor: scaled once
          properties_.push_back({property, property->GetPointSize(), property->GetLineWidth()});
          property->SetPointSize(property->GetPointSize() * factor);
          property->SetLineWidth(property->GetLineWidth() * factor);
        }
      }
    }
  }
  ~MagnifiedDecorations() {
    for (auto it = cameras_.rbegin(); it != cameras_.rend(); ++it)
      it->camera->SetWindowCenter(it->x, it->y);
    for (auto it = fonts_.rbegin(); it != fonts_.rend(); ++it)
      it->first->SetFontSize(it->second);
    for (auto it = widths_.rbegin(); it != widths_.rend(); ++it)
      it->first->SetVerticalTitleSeparation(it->second);
    for (auto it = properties_.rbegin(); it != properties_.rend(); ++it) {
      it->property->SetPointSize(it->point_size);
      it->property->SetLineWidth(it->line_width);
    }
  }
  MagnifiedDecorations(const MagnifiedDecorations&) = delete;
  MagnifiedDecorations& operator=(const MagnifiedDecorations&) = delete;

 private:
  void scale(vtkTextProperty* text, int factor) {
    if (!text || !seen_.insert(text).second)
      return;
    fonts_.push_back({text, text->GetFontSize()});
    text->SetFontSize(text->GetFontSize() * factor);
  }

  struct SavedProperty {
    vtkProperty* property;
    float point_size;
    float line_width;
  };
  std::vector<std::pair<vtkTextProperty*, int>> fonts_;
  std::vector<std::pair<vtkScalarBarActor*, int>> widths_;
  std::vector<SavedProperty> properties_;
  struct SavedCenter {
    vtkCamera* camera;
    double x;
    double y;
  };
  std::vector<SavedCenter> cameras_;
  std::set<const void*> seen_;  // every property scaled, each once
};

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
  QImage image;
  {
    const MagnifiedDecorations magnified(*window, magnification);
    vtkNew<vtkWindowToImageFilter> filter;
    filter->SetInput(window);
    filter->SetScale(magnification, magnification);
    filter->SetInputBufferTypeToRGB();
    filter->ReadFrontBufferOff();
    filter->ShouldRerenderOn();
    filter->Update();
    image = toQImage(*filter->GetOutput());
  }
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
