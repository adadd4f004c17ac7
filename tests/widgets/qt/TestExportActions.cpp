// File > Export (ExportActions): every entry point writes a file that reads back with the core's
// content, screenshots are rendered again at their scale, and a failed export leaves the session
// as it was. The session registers the first two stops of sample_data/box-room at 10 cm.

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QtTest>

#include "GuiTestMain.h"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkXMLImageDataReader.h>

#include "ExportReadBack.h"
#include "TestData.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/io/PointCloudFile.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/widgets/ExportActions.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace pvgrid;
using namespace pvgrid::widgets;

namespace {

/// Mean absolute difference of two equally sized images over R, G and B (0..255).
double meanDifference(const QImage& a, const QImage& b) {
  const QImage x = a.convertToFormat(QImage::Format_RGB888);
  const QImage y = b.convertToFormat(QImage::Format_RGB888);
  double sum = 0.0;
  for (int row = 0; row < x.height(); ++row) {
    const uchar* p = x.constScanLine(row);
    const uchar* q = y.constScanLine(row);
    for (int i = 0; i < 3 * x.width(); ++i)
      sum += std::abs(int(p[i]) - int(q[i]));
  }
  return sum / (3.0 * x.width() * x.height());
}

}  // namespace

class TestExportActions : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<WorkbenchSession> session_;
  std::unique_ptr<SideBySideView> views_;
  std::unique_ptr<ExportActions> actions_;
  QString dir_;
  /// A threshold other than the default, so that the exports must follow the view's.
  const ProbabilityRange range_{0.6, 1.0, false};

  std::string file(const char* name) const { return (dir_ + "/" + name).toStdString(); }
  const VoxelGrid& map() const { return *session_->currentMap(); }

  /// Shows `spec` in `view`, a window of its own at 300 x 200; false when it never appears.
  static bool showAt300x200(SceneView& view, const SceneSpec& spec) {
    view.resize(300, 200);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view))
      return false;
    view.showScene(spec, true);
    return true;
  }

  /// Runs one export entry point to completion; fails the test on an error.
  bool runExport(bool started) {
    if (!started)
      return false;
    if (!actions_->waitForFinished(60000))
      return false;
    return actions_->lastError().isEmpty();
  }

 private slots:
  void initTestCase() {
    Dataset dataset = loadDataset(test::sourcePath("sample_data/box-room"));
    dataset.stops.erase(dataset.stops.begin() + 2, dataset.stops.end());
    RegistrationOptions options;
    options.occupancy.resolution = 0.10;
    options.evaluate_accuracy = false;
    session_ = std::make_unique<WorkbenchSession>();
    session_->setRegistrationOptions(options);
    views_ = std::make_unique<SideBySideView>(*session_);
    views_->resize(640, 320);
    views_->show();
    QVERIFY(QTest::qWaitForWindowExposed(views_.get()));
    actions_ = std::make_unique<ExportActions>(*session_, *views_, *views_);
    session_->setDataset(std::make_shared<const Dataset>(std::move(dataset)), "box-room (2 stops)");
    session_->runner().waitForFinished();
    QCOMPARE(session_->completedSteps(), 2);
    session_->setCurrentStep(1);
    views_->setThreshold(range_);
    QVERIFY(session_->currentMap() != nullptr);
    dir_ = QString::fromStdString(test::temporaryDirectory("export-actions"));
  }

  void meshesHoldTheCoresFacesOfTheThreshold() {
    const SurfaceMesh mesh = buildCellFaceMesh(map(), range_);
    const std::size_t faces = test::exposedFaces(map(), range_);
    QCOMPARE(mesh.faceCount(), faces);
    QVERIFY(faces > 500);
    QSignalSpy progress(actions_.get(), &ExportActions::progressChanged);
    QVERIFY(actions_->exportMesh(QString::fromStdString(file("faces.ply"))));
    QVERIFY(actions_->isBusy());  // on the worker thread, not done inside the call
    QVERIFY(runExport(true));
    QVERIFY(progress.count() > 0);
    QVERIFY2(actions_->lastSummary().startsWith("wrote "), qPrintable(actions_->lastSummary()));
    QCOMPARE(test::readMeshBack(file("faces.ply")).polygons, static_cast<long long>(faces));
    QVERIFY(runExport(actions_->exportMesh(QString::fromStdString(file("faces.stl")))));
    QCOMPARE(test::readMeshBack(file("faces.stl")).polygons, static_cast<long long>(2 * faces));
    QVERIFY(runExport(actions_->exportMesh(QString::fromStdString(file("faces.obj")))));
    QCOMPARE(test::readMeshBack(file("faces.obj")).polygons, static_cast<long long>(faces));
    QVERIFY(runExport(actions_->exportMesh(QString::fromStdString(file("faces.gltf")))));
    const test::MeshReadBack gltf = test::readMeshBack(file("faces.gltf"));
    QCOMPARE(gltf.polygons, static_cast<long long>(2 * faces));
    QCOMPARE(gltf.points, static_cast<long long>(mesh.vertices.size()));
  }

  void volumeIsTheDenseExportOfTheMap() {
    QVERIFY(runExport(actions_->exportVolume(QString::fromStdString(file("map.vti")))));
    const DenseVolume volume = exportObservedVolume(map());
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file("map.vti").c_str());
    reader->Update();
    int dims[3];
    reader->GetOutput()->GetDimensions(dims);
    for (int a = 0; a < 3; ++a)
      QCOMPARE(dims[a], volume.lattice.dims[a]);
    vtkDataArray* p = reader->GetOutput()->GetPointData()->GetArray("p");
    QVERIFY(p != nullptr);
    QCOMPARE(static_cast<std::size_t>(p->GetNumberOfTuples()), volume.probability.size());
    for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i)
      QCOMPARE(static_cast<float>(p->GetComponent(i, 0)), volume.probability[i]);
  }

  void cloudIsTheCurrentStopsPoints() {
    const std::size_t points = session_->stopCloudWorld(1)->hitCount();
    QVERIFY(points > 100000);
    for (const char* name : {"stop.pcd", "stop.xyz"}) {
      QVERIFY(runExport(actions_->exportCloud(QString::fromStdString(file(name)))));
      QCOMPARE(readPointCloud(file(name)).hitCount(), points);
    }
  }

  void mapReloadsWithTheSameCells() {
    QVERIFY(runExport(actions_->exportMap(QString::fromStdString(file("map.pvg")))));
    const VoxelGrid reloaded = readMapFile(file("map.pvg"));
    QCOMPARE(reloaded.resolution(), map().resolution());
    QCOMPARE(reloaded.counts().observed(), map().counts().observed());
    QCOMPARE(reloaded.counts().occupied, map().counts().occupied);
    std::size_t differing = 0;
    map().forEachCell([&](const VoxelKey& key, float) {
      if (std::abs(reloaded.probability(key) - map().probability(key)) > 1e-6)
        ++differing;
    });
    QCOMPARE(differing, std::size_t(0));
  }

  void cellsCsvHasOneRowPerCellOfTheThreshold() {
    QVERIFY(runExport(actions_->exportCells(QString::fromStdString(file("cells.csv")))));
    const std::vector<std::string> rows = test::textLines(test::readAll(file("cells.csv")));
    QCOMPARE(rows.front(), std::string("x,y,z,p"));
    QCOMPARE(rows.size() - 1, selectCells(map(), range_).size());
    QVERIFY(rows.size() - 1 < map().counts().observed());
  }

  void theShownExportsLeaveOutAHiddenCeiling() {
    // "Shown cells" means what the views show: with the ceiling hidden, the cells and points
    // above the cut are not written either (the files used to hold the whole map and cloud).
    const double cut = 1.2;
    views_->setMaxHeight(cut);
    QVERIFY(runExport(actions_->exportCells(QString::fromStdString(file("low.csv")))));
    const std::vector<std::string> rows = test::textLines(test::readAll(file("low.csv")));
    QCOMPARE(rows.size() - 1, views_->shownCellCount());
    QVERIFY(views_->shownCellCount() < selectCells(map(), range_).size());
    double highest = -1e9;
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const std::size_t a = rows[r].find(',');
      const std::size_t b = rows[r].find(',', a + 1);
      highest = std::max(highest, std::stod(rows[r].substr(b + 1)));
    }
    QVERIFY2(highest <= cut, qPrintable(QString::number(highest)));
    QVERIFY(runExport(actions_->exportMesh(QString::fromStdString(file("low.ply")))));
    QCOMPARE(test::readMeshBack(file("low.ply")).polygons,
             static_cast<long long>(buildCellFaceMesh(map(), range_, cut).faceCount()));
    QVERIFY(buildCellFaceMesh(map(), range_, cut).faceCount() <
            buildCellFaceMesh(map(), range_).faceCount());
    QVERIFY(runExport(actions_->exportCloud(QString::fromStdString(file("low.pcd")))));
    const Cloud low = readPointCloud(file("low.pcd"));
    QVERIFY(low.hitCount() > 1000);
    QVERIFY(low.hitCount() < session_->stopCloudWorld(1)->hitCount());
    for (const Eigen::Vector3f& point : low.points)
      QVERIFY(point.z() <= cut);
    views_->setMaxHeight(std::nullopt);
  }

  void reportNamesEveryStep() {
    const QString report = dir_ + "/report";
    QVERIFY(runExport(actions_->exportReport(report)));
    for (const char* name : {"index.html", "report.md", "pose_error.png", "accuracy.png",
                             "runtime.png", "runtime_parts.png", "compression.png"})
      QVERIFY2(QFile::exists(report + "/" + name), name);
    QFile md(report + "/report.md");
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(md.readAll());
    QVERIFY(text.contains("## Steps"));
    for (int k = 0; k < session_->completedSteps(); ++k) {
      const StepRecord& r = session_->result(k)->record;
      const QString row = QString("| rbf | %1 | %2 | %3 | %4 |")
                              .arg(r.stop)
                              .arg(QString::fromStdString(r.stop_name.empty() ? "-" : r.stop_name))
                              .arg(r.points)
                              .arg(r.cells.occupied);
      QVERIFY2(text.contains(row), qPrintable(row));
    }
  }

  void scaledScreenshotsScaleTheTextAndThePoints() {
    // At scale 2 the title and the cloud's points must be twice as large, as on a screen twice
    // as dense (they used to keep their 1x pixel size over the bigger picture).
    SceneView view;
    SceneSpec spec = views_->cloudScene(1);
    spec.show_axes = false;
    spec.show_scalar_bar = false;
    QVERIFY(showAt300x200(view, spec));
    const auto dark = [](const QImage& image, int rows) {
      int n = 0;  // the title's dark pixels in the top rows, left half
      for (int y = 0; y < rows; ++y)
        for (int x = 0; x < image.width() / 2; ++x)
          n += qGray(image.pixel(x, y)) < 128 ? 1 : 0;
      return n;
    };
    const auto drawn = [](const QImage& image) {
      int n = 0;
      for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
          n += image.pixelColor(x, y) != QColor(Qt::white) ? 1 : 0;
      return n;
    };
    const QImage one = renderViewImage(view, 1.0);
    const QImage two = renderViewImage(view, 2.0);
    QCOMPARE(two.size(), one.size() * 2);
    const int title_one = dark(one, 20);
    const int title_two = dark(two, 40);
    QVERIFY2(title_one > 20 && title_two > 3 * title_one,
             qPrintable(QString("title %1 -> %2 pixels").arg(title_one).arg(title_two)));
    QVERIFY2(drawn(two) > 3 * drawn(one),
             qPrintable(QString("drawn %1 -> %2 pixels").arg(drawn(one)).arg(drawn(two))));
    // The view itself is as it was.
    const QImage again = renderViewImage(view, 1.0);
    QCOMPARE(dark(again, 20), title_one);

    // With a scalar bar the camera looks off-axis (SetWindowCenter): the picture at scale 2 must
    // be framed as at scale 1 (it came out shifted right by about 24 of 300 pixels).
    SceneSpec with_bar = views_->mapScene(1);
    with_bar.show_axes = false;
    with_bar.title.clear();
    view.showScene(with_bar, true);
    const auto dataColumns = [](const QImage& image) {
      // The first and last columns with a non-white pixel, left of the bar (the left 70 %).
      int first = image.width();
      int last = -1;
      for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width() * 7 / 10; ++x) {
          if (image.pixelColor(x, y) != QColor(Qt::white)) {
            first = std::min(first, x);
            last = std::max(last, x);
          }
        }
      }
      return std::make_pair(first, last);
    };
    const auto [first_one, last_one] = dataColumns(renderViewImage(view, 1.0));
    const auto [first_two, last_two] = dataColumns(renderViewImage(view, 2.0));
    QVERIFY(last_one > first_one);
    QVERIFY2(
        std::abs(first_two / 2.0 - first_one) <= 2.0 && std::abs(last_two / 2.0 - last_one) <= 2.0,
        qPrintable(QString("1x %1..%2, 2x %3..%4")
                       .arg(first_one)
                       .arg(last_one)
                       .arg(first_two)
                       .arg(last_two)));
  }

  void scaledViewScreenshotIsRenderedAgain() {
    // A view of its own (no decorations) at 300 x 200, then the same view at 600 x 400.
    SceneView view;
    SceneSpec spec = views_->mapScene(1);
    spec.title.clear();
    spec.show_axes = false;
    spec.show_scalar_bar = false;
    QVERIFY(showAt300x200(view, spec));
    const QImage one = renderViewImage(view, 1.0);
    const QString path = dir_ + "/view-2x.png";
    QCOMPARE(saveViewScreenshot(view, path, 2.0), QString());
    const QImage two(path);
    QCOMPARE(two.size(), one.size() * 2);
    int drawn = 0;  // pixels of the map, not of the white background
    for (int y = 0; y < two.height(); y += 2)
      for (int x = 0; x < two.width(); x += 2)
        drawn += two.pixelColor(x, y) != QColor(Qt::white) ? 1 : 0;
    QVERIFY2(drawn > two.width() * two.height() / 4 / 20, "the screenshot shows no map");
    view.resize(600, 400);
    QTest::qWait(50);
    const QImage big = renderViewImage(view, 1.0);
    QCOMPARE(big.size(), two.size());
    const QImage upscaled = one.scaled(two.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    const double rendered = meanDifference(two, big);
    const double enlarged = meanDifference(upscaled, big);
    qInfo("mean difference to a 600 x 400 render: scale 2 %.3f, 1x enlarged %.3f", rendered,
          enlarged);
    QVERIFY2(rendered < 0.5 * enlarged, "the 2x screenshot is no better than enlarged pixels");
    QVERIFY(rendered < 2.0);
  }

  void viewAndWindowScreenshotsHaveTheScaledSize() {
    const QString cloud = dir_ + "/cloud-2x.png";
    const QString map = dir_ + "/map-2x.png";
    const QString window = dir_ + "/window-2x.png";
    QVERIFY(actions_->saveCloudViewScreenshot(cloud, 2.0));
    QVERIFY(actions_->saveMapViewScreenshot(map, 2.0));
    QVERIFY(actions_->saveWindowScreenshot(window, 2.0));
    QCOMPARE(QImage(cloud).size(), views_->cloudView().size() * 2);
    QCOMPARE(QImage(map).size(), views_->mapView().size() * 2);
    QCOMPARE(QImage(window).size(), views_->size() * 2);
    // The window's map view is the re-rendered one, in its place.
    const QImage composed = QImage(window).copy(QRect(
        views_->mapView().mapTo(views_.get(), QPoint(0, 0)) * 2, views_->mapView().size() * 2));
    QVERIFY(meanDifference(composed, QImage(map)) < 2.0);
  }

  void unwritablePathReportsTheFileAndKeepsTheSession() {
    const QString blocker = dir_ + "/not-a-folder";
    {
      QFile f(blocker);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("x");
    }
    const std::shared_ptr<const VoxelGrid> before = session_->currentMap();
    const QString path = blocker + "/mesh.ply";
    QSignalSpy failed(actions_.get(), &ExportActions::exportFailed);
    QVERIFY(actions_->exportMesh(path));
    QVERIFY(actions_->waitForFinished(60000));
    QCOMPARE(failed.count(), 1);
    QCOMPARE(failed.front().at(0).toString(), path);
    QVERIFY2(actions_->lastError().contains(path), qPrintable(actions_->lastError()));
    QVERIFY(!actions_->saveMapViewScreenshot(blocker + "/shot.png"));
    QVERIFY2(actions_->lastError().contains(blocker + "/shot.png"),
             qPrintable(actions_->lastError()));
    QVERIFY(!actions_->exportMap(dir_ + "/map.txt"));
    QVERIFY(actions_->lastError().contains(dir_ + "/map.txt"));
    QVERIFY(session_->dataset() != nullptr);
    QCOMPARE(session_->completedSteps(), 2);
    QVERIFY(session_->currentMap() == before);
    QVERIFY(!QFile::exists(path));
  }
};

PVGRID_GUI_TEST_MAIN(TestExportActions)
#include "TestExportActions.moc"
