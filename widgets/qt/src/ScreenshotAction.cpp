#include "pvgrid/widgets/ScreenshotAction.h"

#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include "pvgrid/widgets/SceneView.h"

namespace pvgrid::widgets {
namespace {

QString writeImage(QImage image, const QString& path, double scale) {
  if (image.isNull())
    return QObject::tr("nothing to capture for %1").arg(path);
  if (scale <= 0.0 || scale > 8.0)
    return QObject::tr("screenshot scale must be in (0, 8]");
  if (scale != 1.0) {
    image = image.scaled(image.size() * scale, Qt::KeepAspectRatio, Qt::SmoothTransformation);
  }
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

QString saveWindowScreenshot(QWidget& window, const QString& path, double scale) {
  QApplication::processEvents();
  return writeImage(window.grab().toImage(), path, scale);
}

QString saveViewScreenshot(SceneView& view, const QString& path, double scale) {
  return writeImage(view.grabImage(), path, scale);
}

}  // namespace pvgrid::widgets
