#include <QVTKOpenGLNativeWidget.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QtTest>

#include "GuiInput.h"
#include "GuiTestMain.h"

#include <memory>

#include "SampleDataset.h"
#include "TestData.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Gradient.h"
#include "pvgrid/analysis/GradientArrows.h"
#include "pvgrid/map/CellHistory.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/widgets/CellPickPanel.h"
#include "pvgrid/widgets/CursorProbe.h"
#include "pvgrid/widgets/MapLayersPanel.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/ViewPicking.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace pvgrid;
using namespace pvgrid::widgets;

/// Picking a cell, the cursor probe and the map layers, on the first stops of the box room.
class TestCellPick : public QObject {
  Q_OBJECT
 private:
  /// Stops registered: four keep the suite quick on 2 cores and still give several stops per
  /// cell.
  static constexpr int kStops = 4;
  std::unique_ptr<WorkbenchSession> session_;
  std::unique_ptr<SideBySideView> views_;
  std::unique_ptr<CellPickPanel> pick_;
  std::unique_ptr<MapLayersPanel> layers_;
  std::unique_ptr<CursorProbe> probe_;

  int last() const { return session_->completedSteps() - 1; }
  const VoxelGrid& map() const { return *session_->currentMap(); }

  /// The history the core gives for `key` from the session's stop clouds 0..step.
  CellHistory expectedHistory(const VoxelKey& key) const {
    std::vector<Cloud> clouds;
    for (int k = 0; k <= session_->currentStep(); ++k)
      clouds.push_back(*session_->stopCloudWorld(k));
    return cellHistory(clouds, key, map().options());
  }

  /// The cell of the largest log-odds: a wall several stops hit.
  VoxelKey strongWall() const {
    VoxelKey best;
    float best_l = -1e9f;
    map().forEachCell([&](const VoxelKey& key, float l) {
      if (l > best_l) {
        best_l = l;
        best = key;
      }
    });
    return best;
  }

  /// The first cell the map view draws (occupied) along the view ray of `pixel`, marching the
  /// grid in steps of 1/50 cell from the near to the far plane: what pickAt must return.
  std::optional<VoxelKey> firstOccupiedAlongRay(const QPoint& pixel) const {
    vtkRenderer* renderer = views_->mapView().renderer();
    const Eigen::Vector2d d = displayPointOf(views_->mapView(), pixel);
    Eigen::Vector3d ends[2];
    for (int i = 0; i < 2; ++i) {
      renderer->SetDisplayPoint(d.x(), d.y(), i);
      renderer->DisplayToWorld();
      const double* w = renderer->GetWorldPoint();
      ends[i] = Eigen::Vector3d(w[0], w[1], w[2]) / w[3];
    }
    const double step = map().resolution() / 50.0;
    const Eigen::Vector3d dir = (ends[1] - ends[0]).normalized();
    const double length = (ends[1] - ends[0]).norm();
    for (double t = 0.0; t < length; t += step) {
      const VoxelKey key = map().keyOf(ends[0] + t * dir);
      if (map().state(key) == CellState::Occupied)
        return key;
    }
    return std::nullopt;
  }

  static void compareHistories(const CellHistory& got, const CellHistory& expected) {
    QCOMPARE(got.stops.size(), expected.stops.size());
    for (std::size_t i = 0; i < got.stops.size(); ++i) {
      QCOMPARE(got.stops[i].stop, expected.stops[i].stop);
      QCOMPARE(got.stops[i].hit, expected.stops[i].hit);
      QCOMPARE(got.stops[i].crossed, expected.stops[i].crossed);
      QCOMPARE(got.stops[i].hit_beams, expected.stops[i].hit_beams);
      QCOMPARE(got.stops[i].crossing_beams, expected.stops[i].crossing_beams);
    }
  }

  QVTKOpenGLNativeWidget* mapWidget() const {
    return views_->mapView().findChild<QVTKOpenGLNativeWidget*>();
  }

 private slots:
  void initTestCase() {
    session_ = std::make_unique<WorkbenchSession>();
    RegistrationOptions options;
    options.occupancy.resolution = 0.10;
    options.evaluate_accuracy = false;
    // One matching stage: the test checks the panels against the session, not the accuracy.
    options.schedule = {{0.10, 0.50, 30, 4000}};
    session_->setRegistrationOptions(options);
    views_ = std::make_unique<SideBySideView>(*session_);
    pick_ = std::make_unique<CellPickPanel>(*session_, *views_);
    layers_ = std::make_unique<MapLayersPanel>(*session_, *views_);
    probe_ = std::make_unique<CursorProbe>(*views_);
    connect(pick_.get(), &CellPickPanel::cellPicked, layers_.get(), &MapLayersPanel::setPickedCell);
    views_->resize(800, 400);
    views_->show();
    QVERIFY(QTest::qWaitForWindowExposed(views_.get()));
    QElapsedTimer timer;
    timer.start();
    session_->setDataset(test::sampleDatasetPrefix(kStops), "box-room");
    session_->runner().waitForFinished();
    QCoreApplication::processEvents();
    qInfo("registered %d stops in %lld ms", kStops, static_cast<long long>(timer.elapsed()));
    QCOMPARE(session_->completedSteps(), kStops);
    session_->setCurrentStep(last());
    views_->setCameraPreset(CameraPreset::Iso);
  }

  void pickingACellCentreGivesTheCoresValuesAndHistory() {
    const VoxelKey wall = strongWall();
    const PickedCell cell = pick_->pickCell(map().centerOf(wall));
    QVERIFY(cell.valid);
    QCOMPARE(cell.key, wall);
    QCOMPARE(cell.step, last());
    QCOMPARE(cell.probability, map().probability(wall));
    QCOMPARE(cell.log_odds, map().cell(wall).log_odds);
    QCOMPARE(cell.state, CellState::Occupied);
    QVERIFY(cell.history.has_value());
    const CellHistory expected = expectedHistory(wall);
    compareHistories(*cell.history, expected);
    QVERIFY(expected.hitStops() >= 1);
    QVERIFY(pick_->text().contains(QString("hit by stops: %1").arg(hitStopList(expected))));
    qInfo("cell (%d, %d, %d): p %.4f, hit by %zu stops, crossed by %zu", wall.x, wall.y, wall.z,
          cell.probability, expected.hitStops(), expected.crossingStops());
  }

  void thePickedCellIsOutlinedInTheMapView() {
    const VoxelKey wall = strongWall();
    pick_->pickCell(map().centerOf(wall));
    const SceneSpec outline = views_->mapView().overlay(CellPickPanel::kOverlayName);
    QCOMPARE(outline.streamlines.size(), std::size_t(1));
    QCOMPARE(outline.streamlines[0].lines->size(), std::size_t(12));
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Streamline& edge : *outline.streamlines[0].lines)
      mean += 0.5 * (edge.points.front() + edge.points.back());
    QVERIFY(((mean / 12.0) - map().centerOf(wall)).norm() < 1e-9);
    pick_->clearPick();
    QVERIFY(views_->mapView().overlay(CellPickPanel::kOverlayName).streamlines.empty());
  }

  void pickingAPixelGivesTheWallTheViewShowsThere() {
    views_->mapView().render();
    const QSize size = views_->mapView().size();
    int hits = 0;
    for (int i = 1; i < 6; ++i) {
      for (int j = 1; j < 6; ++j) {
        const QPoint pixel(size.width() * i / 6, size.height() * j / 6);
        const std::optional<VoxelKey> expected = firstOccupiedAlongRay(pixel);
        const PickedCell cell = pick_->pickAt(pixel);
        QCOMPARE(cell.valid, expected.has_value());
        if (!expected)
          continue;
        ++hits;
        QCOMPARE(cell.key, *expected);
        QCOMPARE(cell.probability, map().probability(*expected));
        QCOMPARE(cell.state, CellState::Occupied);
        QVERIFY(cell.surface_point.has_value());
        compareHistories(*cell.history, expectedHistory(*expected));
      }
    }
    qInfo("%d of 25 pixels show a wall", hits);
    QVERIFY(hits >= 5);
  }

  void aClickWithoutDragPicksAndADragDoesNot() {
    const QPoint centre(views_->mapView().width() / 2, views_->mapView().height() / 2);
    const std::optional<VoxelKey> expected = firstOccupiedAlongRay(centre);
    QVERIFY(expected.has_value());
    pick_->clearPick();
    QVERIFY(mapWidget() != nullptr);
    QTest::mouseClick(mapWidget(), Qt::LeftButton, Qt::NoModifier, centre);
    QVERIFY(pick_->picked().valid);
    QCOMPARE(pick_->picked().key, *expected);
    pick_->clearPick();
    QTest::mousePress(mapWidget(), Qt::LeftButton, Qt::NoModifier, centre);
    test::sendMouseMove(mapWidget(), centre + QPoint(40, 10), Qt::LeftButton);
    QTest::mouseRelease(mapWidget(), Qt::LeftButton, Qt::NoModifier, centre + QPoint(40, 10));
    QVERIFY(!pick_->picked().valid);
    views_->setCameraPreset(CameraPreset::Iso);
  }

  void cursorProbeReportsTheSurfaceUnderTheMouse() {
    views_->mapView().render();
    const QPoint centre(views_->mapView().width() / 2, views_->mapView().height() / 2);
    const PickedCell cell = pick_->pickAt(centre);
    QVERIFY(cell.valid);
    QSignalSpy texts(probe_.get(), &CursorProbe::textChanged);
    const std::optional<Eigen::Vector3d> at = probe_->probe(views_->mapView(), centre);
    QVERIFY(at.has_value());
    // The depth buffer's point and the picker's face point agree within a few depth steps.
    QVERIFY((*at - *cell.surface_point).norm() < 0.5 * map().resolution());
    QCOMPARE(texts.count(), 1);
    QVERIFY(texts.last().at(0).toString().startsWith("map: x "));
    QVERIFY(!probe_->probe(views_->mapView(), QPoint(2, views_->mapView().height() - 3)));
    QCOMPARE(probe_->position().has_value(), false);
    pick_->clearPick();
  }

  void gradientOverlayHoldsTheCoresArrowCount() {
    MapLayerOptions options;
    options.arrows = true;
    options.arrow_spacing_cells = 2;
    layers_->setOptions(options);
    layers_->waitForIdle();
    const SceneSpec overlay = views_->mapView().overlay(MapLayersPanel::kArrowsOverlay);
    QCOMPARE(overlay.arrows.size(), std::size_t(1));

    DenseExportOptions dense;
    dense.padding_cells = 1;
    const DenseVolume volume = exportDenseVolume(map(), map().bounds(), dense);
    const GradientField field = computeGradient(volume);
    ArrowOptions arrow_options;
    arrow_options.stride = 2;
    arrow_options.min_magnitude = 0.35 * field.maxMagnitude();
    arrow_options.pick = ArrowPick::Strongest;
    const ArrowSamples expected = sampleArrows(field, arrow_options);
    QVERIFY(expected.size() > 50);
    QCOMPARE(overlay.arrows[0].arrows->size(), expected.size());
    QCOMPARE(overlay.arrows[0].arrows->positions, expected.positions);
    qInfo("%zu arrows at a spacing of 2 cells", expected.size());
  }

  void trajectoryOverlayHoldsOnePosePerRegisteredStopUpToTheStep() {
    MapLayerOptions options;
    options.trajectory = true;
    options.sigma_scale = 2.0;
    layers_->setOptions(options);
    for (int step : {1, last()}) {
      session_->setCurrentStep(step);
      layers_->waitForIdle();
      const SceneSpec overlay = views_->mapView().overlay(MapLayersPanel::kTrajectoryOverlay);
      QCOMPARE(overlay.trajectories.size(), std::size_t(1));
      const auto& stops = *overlay.trajectories[0].stops;
      QCOMPARE(static_cast<int>(stops.size()), step + 1);
      QCOMPARE(overlay.trajectories[0].sigma_scale, 2.0);
      // Markers sized from the map and at least 2.5 cells: they stand out of the floor.
      QCOMPARE(overlay.trajectories[0].marker_radius, trajectoryMarkerRadius(&map()));
      QVERIFY(overlay.trajectories[0].marker_radius >= 2.5 * map().resolution());
      QVERIFY(overlay.trajectories[0].marker_radius >= 0.012 * 6.0);  // the room: 10 x 6 m
      for (int k = 0; k <= step; ++k) {
        const StepRecord& record = session_->result(k)->record;
        QVERIFY(stops[k].posterior.has_value());
        QCOMPARE(stops[k].posterior->mean.position, record.posterior.mean.position);
        QCOMPARE(stops[k].prior->mean.position, record.prior.mean.position);
        QCOMPARE(stops[k].measurement.has_value(), record.measurement.has_value());
      }
    }
  }

  void streamlinesAndPathStartAtThePickedCellAndTheStop() {
    const VoxelKey wall = strongWall();
    pick_->pickCell(map().centerOf(wall));
    MapLayerOptions options;
    options.streamlines = true;
    options.path = true;
    layers_->setOptions(options);
    layers_->waitForIdle();
    const SceneSpec lines = views_->mapView().overlay(MapLayersPanel::kStreamlinesOverlay);
    QCOMPARE(lines.streamlines.size(), std::size_t(1));
    const std::vector<Eigen::Vector3d> seeds = seedsAroundCell(map(), wall);
    QVERIFY(!seeds.empty());
    QCOMPARE(lines.streamlines[0].lines->size(), seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i)
      QCOMPARE((*lines.streamlines[0].lines)[i].points.front(), seeds[i]);
    const SceneSpec path = views_->mapView().overlay(MapLayersPanel::kPathOverlay);
    QCOMPARE(path.paths.size(), std::size_t(1));
    QCOMPARE(path.paths[0].goal, map().centerOf(wall));
    const Cloud& stop_cloud = *session_->stopCloudWorld(session_->currentStep());
    const Eigen::Vector3d scanner = *scannerPositionOf(stop_cloud);
    QVERIFY((scanner - session_->stopPose(session_->currentStep()).position).norm() < 2.0);
    QCOMPARE(path.paths[0].path->points.front(), scanner);
    QVERIFY(path.paths[0].path->stop != PathStop::InvalidStart);
    QVERIFY(path.paths[0].path->points.size() > 1);
    qInfo("path: %s", layers_->status().toUtf8().constData());
  }

  void togglingOffRemovesTheOverlays() {
    MapLayerOptions options;
    options.arrows = true;
    options.trajectory = true;
    layers_->setOptions(options);
    layers_->waitForIdle();
    QVERIFY(!views_->mapView().overlay(MapLayersPanel::kArrowsOverlay).arrows.empty());
    layers_->setOptions(MapLayerOptions{});
    layers_->waitForIdle();
    for (const char* name : {MapLayersPanel::kArrowsOverlay, MapLayersPanel::kStreamlinesOverlay,
                             MapLayersPanel::kPathOverlay, MapLayersPanel::kTrajectoryOverlay}) {
      const SceneSpec overlay = views_->mapView().overlay(name);
      QVERIFY(overlay.arrows.empty() && overlay.streamlines.empty() && overlay.paths.empty() &&
              overlay.trajectories.empty());
    }
  }

  void aMapFileAloneSaysTheStopsAreNotAvailable() {
    const std::shared_ptr<const VoxelGrid> grid = session_->currentMap();
    const VoxelKey wall = strongWall();
    session_->setMap(grid, "map.pvg");
    const PickedCell cell = pick_->pickCell(grid->centerOf(wall));
    QVERIFY(cell.valid);
    QCOMPARE(cell.probability, grid->probability(wall));
    QVERIFY(!cell.history.has_value());
    QVERIFY(pick_->text().contains("not available"));
  }

  /// Timings on a map file of your own (PVGRID_PICK_BENCH_MAP=map.pvg); skipped otherwise.
  void measuredOnALargeMapFile() {
    const QByteArray path = qgetenv("PVGRID_PICK_BENCH_MAP");
    if (path.isEmpty())
      QSKIP("set PVGRID_PICK_BENCH_MAP to a map file to measure");
    QElapsedTimer timer;
    timer.start();
    session_->setMap(std::make_shared<const VoxelGrid>(readMapFile(path.toStdString())), path);
    views_->setCameraPreset(CameraPreset::Iso);
    qInfo("map shown in %lld ms (%zu cells)", static_cast<long long>(timer.restart()),
          views_->shownCellCount());
    // Every 10th pixel: where the depth buffer shows a surface, pick (the outline is cleared
    // first, so the probe sees the map alone).
    QPoint centre(views_->mapView().width() / 2, views_->mapView().height() / 2);
    int surface = 0;
    int picked = 0;
    qint64 pick_ms = 0;
    for (int x = 0; x < views_->mapView().width(); x += 10) {
      for (int y = 0; y < views_->mapView().height(); y += 10) {
        pick_->clearPick();
        if (!probe_->probe(views_->mapView(), QPoint(x, y)))
          continue;
        ++surface;
        centre = QPoint(x, y);
        timer.restart();
        picked += pick_->pickAt(centre).valid ? 1 : 0;
        pick_ms += timer.elapsed();
      }
    }
    qInfo("%d of %d surface pixels picked a cell, %.1f ms per pick", picked, surface,
          surface ? static_cast<double>(pick_ms) / surface : 0.0);
    timer.restart();
    for (int i = 0; i < 5; ++i)
      pickFace(views_->mapView(), centre, [](const SurfaceHit&) { return true; });
    qInfo("vtkCellPicker alone: %.1f ms per pick", timer.restart() / 5.0);
    for (int i = 0; i < 5; ++i)
      views_->mapView().render();
    qInfo("one render of the map view: %.1f ms", timer.restart() / 5.0);
    for (int i = 0; i < 20; ++i)
      probe_->probe(views_->mapView(), centre + QPoint(i, i));
    qInfo("cursor probe: %.2f ms each", timer.restart() / 20.0);
    MapLayerOptions options;
    options.arrows = true;
    layers_->setOptions(options);
    qInfo("arrows requested in %lld ms (GUI thread)", static_cast<long long>(timer.restart()));
    layers_->waitForIdle();
    qInfo("arrows drawn after %lld ms: %s", static_cast<long long>(timer.restart()),
          layers_->status().toUtf8().constData());
    options.arrow_spacing_cells = 6;
    layers_->setOptions(options);
    layers_->waitForIdle();
    qInfo("spacing 6 (field reused) after %lld ms: %s", static_cast<long long>(timer.restart()),
          layers_->status().toUtf8().constData());
  }
};

PVGRID_GUI_TEST_MAIN(TestCellPick)
#include "TestCellPick.moc"
