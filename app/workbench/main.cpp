// pvgrid-workbench: the desktop program. Also scriptable for documentation, tests and bug
// reports: pvgrid-workbench INPUT [--step K] [--screenshot FILE.png] [--size WxH] [--quit].

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

#include "MainWindow.h"
#include "pvgrid/Version.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace {

void fail(const QString& message) {
  std::fprintf(stderr, "pvgrid-workbench: error: %s\n", qPrintable(message));
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("pvgrid");
  QApplication::setApplicationName("pvgrid-workbench");
  QApplication::setApplicationVersion(pvgrid::version());

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Step through registrations of laser sweeps into a probabilistic voxel grid.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("INPUT",
                               "dataset folder, dataset.json, 3DTK folder, sweep CSV, "
                               "or PCD/PLY/XYZ cloud to open");
  const QCommandLineOption step("step", "go to step K (0-based; default: the last)", "K");
  const QCommandLineOption screenshot("screenshot", "save a PNG of the whole window", "FILE");
  const QCommandLineOption size("size", "window size, e.g. 1600x900", "WxH");
  const QCommandLineOption quit("quit", "quit after opening (and the screenshot)");
  parser.addOptions({step, screenshot, size, quit});
  parser.process(app);

  pvgrid::workbench::MainWindow window;
  if (parser.isSet(size)) {
    int w = 0;
    int h = 0;
    try {
      pvgrid::parseImageSize(parser.value(size).toStdString(), w, h);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    window.resize(w, h);
  }
  const QStringList inputs = parser.positionalArguments();
  if (inputs.size() > 1)
    fail("give at most one INPUT");
  window.show();
  if (!inputs.isEmpty()) {
    const QString error = pvgrid::widgets::OpenAction::openBlocking(window.session(), inputs[0]);
    if (!error.isEmpty()) {
      if (parser.isSet(quit) || parser.isSet(screenshot))
        fail(error);
      window.openAction().report_error(error);
    }
  }
  if (parser.isSet(step)) {
    bool ok = false;
    const int k = parser.value(step).toInt(&ok);
    if (!ok || k < 0 || k >= window.session().stepCount()) {
      fail(QString("--step: expected a step in 0..%1, found '%2'")
               .arg(window.session().stepCount() - 1)
               .arg(parser.value(step)));
    }
    window.session().setCurrentStep(k);
  }
  if (parser.isSet(screenshot) || parser.isSet(quit)) {
    QTimer::singleShot(300, &window, [&] {
      if (parser.isSet(screenshot)) {
        const QString error =
            pvgrid::widgets::saveWindowScreenshot(window, parser.value(screenshot));
        if (!error.isEmpty())
          fail(error);
      }
      if (parser.isSet(quit))
        QApplication::quit();
    });
  }
  return QApplication::exec();
}
