// pvgrid-workbench: the desktop program. Also scriptable for documentation, tests and bug
// reports: pvgrid-workbench INPUT [--step K] [--filter F] [--threshold P_MIN:P_MAX]
// [--resolution R] [--hide-ceiling] [--slice X,Y,Z:NX,NY,NZ] [--colormap NAME]
// [--screenshot FILE.png] [--size WxH] [--quit]. A run with --screenshot or --quit neither reads
// nor writes the saved settings, so the same command gives the same picture on any machine.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QSettings>
#include <QSize>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "MainWindow.h"
#include "pvgrid/Version.h"
#include "pvgrid/pose/PoseFilter.h"
#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/scene/MapLayers.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/RegistrationPanel.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/SlicePanel.h"
#include "pvgrid/widgets/ThresholdPanel.h"
#include "pvgrid/widgets/ViewGraphics.h"
#include "pvgrid/widgets/WorkbenchSession.h"

namespace {

void fail(const QString& message) {
  std::fprintf(stderr, "pvgrid-workbench: error: %s\n", qPrintable(message));
  std::exit(1);
}

/// True when the arguments ask only for --help or --version: those are printed without a
/// display (a QCoreApplication), so they work over ssh and in scripts.
bool printsOnly(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help" || arg == "-?" || arg == "--help-all" || arg == "-v" ||
        arg == "--version") {
      return true;
    }
  }
  return false;
}

/// True when the arguments ask for a screenshot or to quit after opening: a scripted run.
bool scriptedRun(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quit" || arg == "--screenshot" || arg.rfind("--screenshot=", 0) == 0)
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  const bool prints_only = printsOnly(argc, argv);
  const std::unique_ptr<QCoreApplication> app = prints_only
                                                    ? std::make_unique<QCoreApplication>(argc, argv)
                                                    : std::make_unique<QApplication>(argc, argv);
  QCoreApplication::setOrganizationName("pvgrid");
  QCoreApplication::setApplicationName("pvgrid-workbench");
  QCoreApplication::setApplicationVersion(pvgrid::version());
  // A scripted run keeps its settings (layout, colour map, smoothing, recent files) in a folder
  // of its own that starts empty and is removed at exit: the defaults and the command line
  // decide the picture, and the user's saved session is neither read nor changed.
  QTemporaryDir scripted_settings;
  if (scriptedRun(argc, argv) && scripted_settings.isValid()) {
    for (const QSettings::Scope scope : {QSettings::UserScope, QSettings::SystemScope}) {
      QSettings::setPath(QSettings::NativeFormat, scope, scripted_settings.path());
      QSettings::setPath(QSettings::IniFormat, scope, scripted_settings.path());
    }
  }
  if (!prints_only) {
    QGuiApplication::setDesktopFileName("io.github.pvgrid.Workbench");
    QApplication::setWindowIcon(QIcon::fromTheme("io.github.pvgrid.Workbench"));
    // Multisampling: the saved choice, else on for hardware OpenGL only (View > Smooth edges).
    const QVariant smooth = QSettings().value("view/antialiasing");
    pvgrid::widgets::setupViewGraphics(smooth.isValid() ? std::optional<bool>(smooth.toBool())
                                                        : std::nullopt);
  }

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
  const QCommandLineOption quit("quit",
                                "quit after opening (and the screenshot); with --screenshot or "
                                "--quit the saved settings are neither read nor written");
  const QCommandLineOption filter("filter", "pose filter: rbf (default), brf, odometry, matching",
                                  "F");
  const QCommandLineOption threshold("threshold", "cells shown: p in (P_MIN, P_MAX]",
                                     "P_MIN:P_MAX");
  const QCommandLineOption resolution("resolution", "map resolution in metres (default 0.05)", "R");
  const QCommandLineOption hide_ceiling("hide-ceiling",
                                        "hide the room's ceiling (nothing when the map has none)");
  const QCommandLineOption slice("slice",
                                 "slice the map on the plane through X,Y,Z (metres) with normal "
                                 "NX,NY,NZ, as pvgrid render --slice",
                                 "X,Y,Z:NX,NY,NZ");
  const QCommandLineOption colormap(
      "colormap", QString::fromStdString("colour map: " + pvgrid::colorMapNameList()), "NAME");
  parser.addOptions(
      {step, filter, threshold, resolution, hide_ceiling, slice, colormap, screenshot, size, quit});
  parser.process(*app);  // --help and --version print and exit here

  pvgrid::workbench::MainWindow window;
  QSize requested_size;
  if (parser.isSet(size)) {
    int w = 0;
    int h = 0;
    try {
      pvgrid::parseImageSize(parser.value(size).toStdString(), w, h);
    } catch (const std::exception& e) {
      fail(QString("--size: ") + e.what());
    }
    window.resize(w, h);
    requested_size = QSize(w, h);
  }
  if (parser.isSet(screenshot)) {
    // Checked before the (long) registration: only PNG is written, into an existing folder.
    const QFileInfo target(parser.value(screenshot));
    if (target.suffix().compare("png", Qt::CaseInsensitive) != 0)
      fail("--screenshot: expected a file name ending in .png, found '" + target.filePath() + "'");
    if (!target.absoluteDir().exists())
      fail("--screenshot: the folder '" + target.absolutePath() + "' does not exist");
  }
  if (parser.isSet(colormap)) {
    try {
      window.setColorMap(pvgrid::parseColorMap(parser.value(colormap).toStdString()),
                         /*remember=*/false);
    } catch (const std::exception& e) {
      fail(QString("--colormap: ") + e.what());
    }
  }
  pvgrid::RegistrationOptions options = window.session().registrationOptions();
  if (parser.isSet(filter)) {
    const std::string name = parser.value(filter).toStdString();
    const auto names = pvgrid::poseFilterNames();
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      fail("--filter: expected rbf, brf, odometry or matching, found '" + parser.value(filter) +
           "'");
    }
    options.filter = name;
  }
  if (parser.isSet(resolution)) {
    bool ok = false;
    options.occupancy.resolution = parser.value(resolution).toDouble(&ok);
    if (!ok)
      fail("--resolution: expected metres, found '" + parser.value(resolution) + "'");
  }
  try {
    options.validate();
  } catch (const std::exception& e) {
    fail(QString(parser.isSet(resolution) ? "--resolution: " : "") + e.what());
  }
  window.session().setRegistrationOptions(options);
  window.registrationPanel().setOptions(options);
  if (parser.isSet(threshold)) {
    const QStringList parts = parser.value(threshold).split(':');
    bool ok_min = false;
    bool ok_max = false;
    const double p_min = parts.value(0).toDouble(&ok_min);
    const double p_max = parts.value(1).toDouble(&ok_max);
    if (parts.size() != 2 || !ok_min || !ok_max || p_min < 0 || p_max > 1 || p_min >= p_max) {
      fail(
          "--threshold: expected P_MIN:P_MAX with 0 <= P_MIN < P_MAX <= 1 (cells with P_MIN < p <= "
          "P_MAX), found '" +
          parser.value(threshold) + "'");
    }
    window.thresholdPanel().setRange(p_min, p_max);
  }
  std::optional<pvgrid::SlicePlane> slice_plane;
  if (parser.isSet(slice)) {
    try {
      slice_plane = pvgrid::parseSlicePlane(parser.value(slice).toStdString());
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  // --step: a number now, its range once the input is open (before the registration runs).
  int step_k = -1;
  if (parser.isSet(step)) {
    bool ok = false;
    step_k = parser.value(step).toInt(&ok);
    if (!ok || step_k < 0)
      fail("--step: expected a step number 0, 1, ..., found '" + parser.value(step) + "'");
  }
  const bool scripted = parser.isSet(screenshot) || parser.isSet(quit) || parser.isSet(step);
  const QStringList inputs = parser.positionalArguments();
  if (inputs.size() > 1)
    fail("give at most one INPUT");
  window.show();
  if (parser.isSet(size) &&
      (window.width() > requested_size.width() || window.height() > requested_size.height())) {
    // The docks' minimum sizes win over --size: say so rather than save another size silently.
    std::fprintf(stderr,
                 "pvgrid-workbench: note: --size %dx%d is below the window's minimum; it is "
                 "%dx%d\n",
                 requested_size.width(), requested_size.height(), window.width(), window.height());
  }
  if (!inputs.isEmpty()) {
    const QString error = pvgrid::widgets::OpenAction::openBlocking(window.session(), inputs[0]);
    if (!error.isEmpty()) {
      if (parser.isSet(quit) || parser.isSet(screenshot))
        fail(error);
      window.openAction().report_error(error);
    }
  }
  if (parser.isSet(step) && step_k >= window.session().stepCount()) {
    window.session().runner().cancel();
    window.session().runner().waitForFinished();
    fail(QString("--step: expected a step in 0..%1, found '%2'")
             .arg(window.session().stepCount() - 1)
             .arg(parser.value(step)));
  }
  if (scripted)
    window.session().runner().waitForFinished();
  if (parser.isSet(hide_ceiling))
    window.setCeilingHidden(true);
  if (parser.isSet(step))
    window.session().setCurrentStep(step_k);
  if (slice_plane) {
    window.slicePanel().setPlane(slice_plane->point, slice_plane->normal);
    window.slicePanel().setShownIn3D(true);  // a slice asked for is drawn in the map view too
    if (scripted)
      window.slicePanel().waitForSlice();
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
