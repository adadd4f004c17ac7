#include <vtkCommand.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <QApplication>
#include <QSignalSpy>
#include <QtTest>

#include "GuiInput.h"
#include "GuiTestMain.h"

#include <memory>
#include <set>

#include "SampleDataset.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Slice.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/registration/RegistrationOptions.h"
#include "pvgrid/scene/MapLayers.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/SlicePanel.h"
#include "pvgrid/widgets/SlicePlaneWidget.h"
#include "pvgrid/widgets/SliceView2D.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace pvgrid;
using namespace pvgrid::widgets;

/// The slice panel, its plane widget and its 2D view, on a map-only session, against the core's
/// sliceGrid.
class TestSlicePanel : public QObject {
  Q_OBJECT
 private:
  std::shared_ptr<const VoxelGrid> map_a_;
  std::shared_ptr<const VoxelGrid> map_b_;
  std::unique_ptr<WorkbenchSession> session_;
  std::unique_ptr<SideBySideView> views_;
  std::unique_ptr<SliceView2D> view_2d_;
  std::unique_ptr<SlicePanel> panel_;

  /// The first `stops` stops of the sample at odometry, integrated at 10 cm.
  static std::shared_ptr<const VoxelGrid> sampleMap(const Dataset& dataset, int stops) {
    OccupancyOptions options;
    options.resolution = 0.10;
    auto grid = std::make_shared<VoxelGrid>(options);
    for (int k = 0; k < stops; ++k)
      grid->integrate(dataset.stopCloud(k).transformed(dataset.odometryPose(k)), k);
    return grid;
  }

  static Eigen::Vector3d centreOf(const VoxelGrid& grid) {
    const Aabb box = metricBoundsOf(grid.bounds(), grid.resolution());
    return 0.5 * (box.min + box.max);
  }

  /// True when the two slices are the same image, bit for bit.
  static bool sameSlice(const SliceImage& a, const SliceImage& b) {
    return a.width == b.width && a.height == b.height && a.pixel_size == b.pixel_size &&
           a.origin == b.origin && a.basis.u == b.basis.u && a.basis.v == b.basis.v &&
           a.basis.n == b.basis.n && a.probability == b.probability && a.unknown == b.unknown;
  }

  /// The core's slice of `grid` on the panel's plane.
  SliceImage coreSlice(const VoxelGrid& grid) const {
    return sliceGrid(grid, SlicePlane{panel_->planePoint(), panel_->planeNormal()});
  }

  /// Every prop of the map view's renderer.
  std::set<vtkProp*> mapViewProps() const {
    std::set<vtkProp*> props;
    vtkPropCollection* collection = views_->mapView().renderer()->GetViewProps();
    collection->InitTraversal();
    while (vtkProp* prop = collection->GetNextProp())
      props.insert(prop);
    return props;
  }

  /// A known pixel that is more likely occupied than not, and an unknown pixel (-1: none).
  static std::pair<int, int> knownAndUnknown(const SliceImage& slice) {
    int known = -1;
    int unknown = -1;
    for (std::size_t n = 0; n < slice.unknown.size(); ++n) {
      if (slice.unknown[n] && unknown < 0)
        unknown = static_cast<int>(n);
      if (!slice.unknown[n] && slice.probability[n] > 0.5f && known < 0)
        known = static_cast<int>(n);
    }
    return {known, unknown};
  }

 private slots:
  void initTestCase() {
    const Dataset dataset = loadDataset(test::sourcePath("sample_data/box-room"));
    map_a_ = sampleMap(dataset, 2);
    map_b_ = sampleMap(dataset, 4);
    session_ = std::make_unique<WorkbenchSession>();
    views_ = std::make_unique<SideBySideView>(*session_);
    view_2d_ = std::make_unique<SliceView2D>();
    panel_ = std::make_unique<SlicePanel>(*session_, *views_, *view_2d_);
    views_->resize(800, 400);
    views_->show();
    view_2d_->resize(480, 360);
    view_2d_->show();
    QVERIFY(QTest::qWaitForWindowExposed(views_.get()));
    QVERIFY(QTest::qWaitForWindowExposed(view_2d_.get()));
    // Both are off at first: the map view shows the map alone.
    QVERIFY(!panel_->isShownIn3D());
    QVERIFY(!panel_->isPlaneHandleShown());
    session_->setMap(map_a_, "a.pvg");
    QVERIFY(panel_->waitForSlice());
    QVERIFY(views_->mapView().overlay("slice").slices.empty());
    QVERIFY(!panel_->planeWidget().isVisible());
    QVERIFY(panel_->currentSlice() != nullptr);  // the 2D view has it all the same
    panel_->setShownIn3D(true);
    panel_->setPlaneHandleShown(true);
  }

  void firstMapIsSlicedHorizontallyThroughItsCentre() {
    QCOMPARE(panel_->currentMap(), map_a_);
    QCOMPARE(panel_->planeNormal(), Eigen::Vector3d::UnitZ().eval());
    QCOMPARE(panel_->planePoint(), centreOf(*map_a_));
    QVERIFY(panel_->currentSlice() != nullptr);
    QVERIFY(!panel_->currentSlice()->isEmpty());
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
    QCOMPARE(view_2d_->slice(), panel_->currentSlice());
  }

  void presetsGiveAxisAlignedPlanesThroughTheMapsCentre() {
    for (const SliceAxis axis : {SliceAxis::X, SliceAxis::Y, SliceAxis::Z}) {
      const int k = static_cast<int>(axis);
      panel_->setAxisPreset(axis);
      QVERIFY(panel_->waitForSlice());
      QCOMPARE(panel_->planeNormal(), Eigen::Vector3d::Unit(k).eval());
      QCOMPARE(panel_->planePoint(), centreOf(*map_a_));
      QCOMPARE(panel_->currentSlice()->basis.n, Eigen::Vector3d::Unit(k).eval());
      QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
      // Every pixel centre lies on the plane through the centre.
      const SliceImage& slice = *panel_->currentSlice();
      QVERIFY(std::abs(slice.pixelPosition(slice.width - 1, slice.height - 1)[k] -
                       centreOf(*map_a_)[k]) < 1e-9);
    }
  }

  void offsetMovesThePlaneAlongItsNormalToTheCoresSlice() {
    panel_->setAxisPreset(SliceAxis::Z);
    QVERIFY(panel_->waitForSlice());
    const auto before = panel_->currentSlice();
    const Eigen::Vector3d centre = centreOf(*map_a_);
    panel_->setOffset(centre.z() + 0.55);
    QVERIFY(panel_->waitForSlice());
    QCOMPARE(panel_->offset(), centre.z() + 0.55);
    QCOMPARE(panel_->planePoint().x(), centre.x());
    QCOMPARE(panel_->planePoint().y(), centre.y());
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
    QVERIFY(panel_->currentSlice()->probability != before->probability);
    // The offset stays within the map's bounds.
    panel_->setOffset(1e6);
    QVERIFY(panel_->waitForSlice());
    const Aabb box = metricBoundsOf(map_a_->bounds(), map_a_->resolution());
    QCOMPARE(panel_->offsetRange().second, box.max.z());
    QCOMPARE(panel_->offset(), box.max.z());
  }

  void obliquePlaneGivesTheCoresSlice() {
    const Eigen::Vector3d normal(1.0, 0.5, 2.0);
    const Eigen::Vector3d point = centreOf(*map_a_) + Eigen::Vector3d(0.2, -0.3, 0.1);
    panel_->setPlane(point, normal);
    QVERIFY(panel_->waitForSlice());
    QCOMPARE(panel_->planePoint(), point);
    QVERIFY((panel_->planeNormal() - normal.normalized()).norm() < 1e-15);
    const SliceImage core = coreSlice(*map_a_);
    QVERIFY(!core.isEmpty());
    QVERIFY(sameSlice(*panel_->currentSlice(), core));
    // The offset moves an oblique plane along its own normal, too.
    panel_->setOffset(panel_->offset() - 0.4);
    QVERIFY(panel_->waitForSlice());
    QVERIFY(std::abs(panel_->planeNormal().dot(panel_->planePoint() - point) + 0.4) < 1e-12);
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
  }

  void view2DReadsTheCoresValueUnderEachPixel() {
    panel_->setAxisPreset(SliceAxis::Z);
    panel_->setOffset(centreOf(*map_a_).z() - 0.6);
    QVERIFY(panel_->waitForSlice());
    const SliceImage& slice = *panel_->currentSlice();
    const SliceImage core = coreSlice(*map_a_);
    const auto [known, unknown] = knownAndUnknown(core);
    QVERIFY(known >= 0 && unknown >= 0);
    for (const int n : {known, unknown, 0, core.width * core.height - 1}) {
      const int i = n % core.width;
      const int j = n / core.width;
      const QPointF pos = view_2d_->widgetPosOf(i, j);
      const SlicePixel pixel = view_2d_->pixelAt(pos);
      QCOMPARE(pixel.i, i);
      QCOMPARE(pixel.j, j);
      const QString readout = view_2d_->readoutAt(pos);
      const Eigen::Vector3d at = core.pixelPosition(i, j);
      QVERIFY2(readout.startsWith(QString("x %1  y %2  z %3 m")
                                      .arg(at.x(), 0, 'f', 3)
                                      .arg(at.y(), 0, 'f', 3)
                                      .arg(at.z(), 0, 'f', 3)),
               qPrintable(readout));
      if (core.unknown[n]) {
        QVERIFY(!view_2d_->valueAt(pos).has_value());
        QVERIFY2(readout.endsWith(": unknown"), qPrintable(readout));
      } else {
        QCOMPARE(*view_2d_->valueAt(pos), static_cast<double>(core.probability[n]));
        QVERIFY2(readout.endsWith(QString(": p %1").arg(core.probability[n], 0, 'f', 3)),
                 qPrintable(readout));
      }
      // The colour: the colour map at p, unknown grey, as the 3D slice's texture.
      const QRgb colour = view_2d_->colouredImage().pixel(i, slice.height - 1 - j);
      QCOMPARE(colour,
               slicePixelColor(ColorMapName::Viridis, core.probability[n], core.unknown[n] != 0));
    }
    QCOMPARE(qGray(slicePixelColor(ColorMapName::Viridis, 0.5f, true)), 204);
    // Square pixels: the image keeps the slice's aspect ratio.
    const QRectF image = view_2d_->imageRect();
    QVERIFY(std::abs(image.width() / image.height() - double(slice.width) / slice.height) < 1e-9);
    QVERIFY(!view_2d_->pixelAt(image.topLeft() - QPointF(2, 2)).inside);
    QCOMPARE(view_2d_->readoutAt(image.topLeft() - QPointF(2, 2)), QString());
  }

  void aColourMapReachesTheMapViewTheSliceAndItsOverlay() {
    QSignalSpy changed(views_.get(), &SideBySideView::colorMapChanged);
    views_->setColorMap(ColorMapName::Magma);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(views_->colorMap(), ColorMapName::Magma);
    QCOMPARE(views_->mapView().scene().voxels.front().color_map, ColorMapName::Magma);
    QCOMPARE(views_->mapScene(session_->currentStep()).voxels.front().color_map,
             ColorMapName::Magma);
    QCOMPARE(view_2d_->colorMap(), ColorMapName::Magma);
    QCOMPARE(views_->mapView().overlay("slice").slices.front().color_map, ColorMapName::Magma);
    // The 2D view's pixels are recoloured, not only its setting.
    const SliceImage& slice = *panel_->currentSlice();
    const auto [known, unknown] = knownAndUnknown(slice);
    QVERIFY(known >= 0);
    const int i = known % slice.width;
    const int j = known / slice.width;
    QCOMPARE(view_2d_->colouredImage().pixel(i, slice.height - 1 - j),
             slicePixelColor(ColorMapName::Magma, slice.probability[known], false));
    QVERIFY(slicePixelColor(ColorMapName::Magma, slice.probability[known], false) !=
            slicePixelColor(ColorMapName::Viridis, slice.probability[known], false));
    views_->setColorMap(ColorMapName::Magma);  // the same map again: nothing happens
    QCOMPARE(changed.count(), 1);
    views_->setColorMap(ColorMapName::Viridis);
    QCOMPARE(view_2d_->colorMap(), ColorMapName::Viridis);
  }

  void colourBarLabelsNeverOverlap() {
    // 16 px labels: quarters need 4 gaps of 1.15 lines (73.6 px), halves 36.8 px.
    QCOMPARE(colorBarTicks(200.0, 16.0), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
    QCOMPARE(colorBarTicks(73.6, 16.0), (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
    QCOMPARE(colorBarTicks(73.5, 16.0), (std::vector<double>{0.0, 0.5, 1.0}));
    QCOMPARE(colorBarTicks(36.8, 16.0), (std::vector<double>{0.0, 0.5, 1.0}));
    QCOMPARE(colorBarTicks(36.7, 16.0), (std::vector<double>{0.0, 1.0}));
    for (double bar = 20.0; bar < 400.0; bar += 7.0) {
      const std::vector<double> ticks = colorBarTicks(bar, 16.0);
      QVERIFY(ticks.size() == 2 || (ticks[1] - ticks[0]) * bar >= 16.0);
    }
  }

  void axesAlwaysShowAtLeastTwoTicks() {
    // About two ticks asked for over 8 m (-4..4): the round step 5 leaves only 0, so the step
    // falls to 2 (the slice view of a small dock).
    double step = 0.0;
    QCOMPARE(axisTickValues(-4.0, 4.0, 2, &step), (std::vector<double>{-4.0, -2.0, 0.0, 2.0, 4.0}));
    QCOMPARE(step, 2.0);
    QCOMPARE(axisTickValues(0.0, 8.0, 2), (std::vector<double>{0.0, 5.0}));
    QCOMPARE(axisTickValues(-0.3, 4.1, 2), (std::vector<double>{0.0, 2.0, 4.0}));
    QCOMPARE(axisTickValues(0.0, 25.8, 4), (std::vector<double>{0.0, 10.0, 20.0}));
    // 7 cm: the round step 0.05 leaves 0.15 alone, 0.02 gives 0.12, 0.14, 0.16, 0.18.
    const std::vector<double> small = axisTickValues(0.12, 0.19, 3, &step);
    QCOMPARE(small.size(), std::size_t(4));
    QVERIFY(std::abs(small.front() - 0.12) < 1e-12 && std::abs(step - 0.02) < 1e-12);
    for (double lo = -7.0; lo < 3.0; lo += 0.37) {
      for (double extent = 0.05; extent < 40.0; extent *= 1.7) {
        for (const int count : {2, 3, 5}) {
          const std::vector<double> v = axisTickValues(lo, lo + extent, count);
          QVERIFY2(v.size() >= 2, qPrintable(QString("%1 + %2").arg(lo).arg(extent)));
          QVERIFY(v.front() >= lo - 1e-9 && v.back() <= lo + extent + 1e-9);
        }
      }
    }
  }
  void readoutFollowsTheMouse() {
    const SliceImage& slice = *panel_->currentSlice();
    const auto [known, unknown] = knownAndUnknown(slice);
    const QPoint pos = view_2d_->widgetPosOf(known % slice.width, known / slice.width).toPoint();
    test::sendMouseMove(view_2d_.get(), pos);
    QCOMPARE(view_2d_->readout(), view_2d_->readoutAt(pos));
    QVERIFY(view_2d_->readout().contains(": p "));
  }

  void overlayIsInTheMapViewAndTheVoxelSceneIsNotRebuilt() {
    const SceneSpec scene = views_->mapView().scene();
    QCOMPARE(scene.voxels.size(), std::size_t(1));
    panel_->setShownIn3D(false);
    QVERIFY(views_->mapView().overlay("slice").slices.empty());
    const std::set<vtkProp*> without = mapViewProps();
    panel_->setShownIn3D(true);
    const SceneSpec overlay = views_->mapView().overlay("slice");
    QCOMPARE(overlay.slices.size(), std::size_t(1));
    QCOMPARE(overlay.slices.front().slice, panel_->currentSlice());
    QCOMPARE(overlay.slices.front().color_map, ColorMapName::Viridis);
    const std::set<vtkProp*> with = mapViewProps();
    QCOMPARE(with.size(), without.size() + 1);  // one textured quad
    for (int step = 1; step <= 3; ++step) {
      panel_->setOffset(centreOf(*map_a_).z() + 0.2 * step);
      QVERIFY(panel_->waitForSlice());
      const std::set<vtkProp*> now = mapViewProps();
      QCOMPARE(now.size(), with.size());
      for (vtkProp* prop : without)
        QVERIFY2(now.count(prop), "a prop of the voxel scene was replaced");
      QCOMPARE(views_->mapView().overlay("slice").slices.front().slice, panel_->currentSlice());
    }
    QCOMPARE(views_->mapView().scene().voxels.front().grid, scene.voxels.front().grid);
  }

  void planeWidgetFollowsThePanel() {
    panel_->setPlane(centreOf(*map_a_), Eigen::Vector3d(0.0, 1.0, 1.0));
    QVERIFY(panel_->waitForSlice());
    QVERIFY(panel_->planeWidget().isVisible());
    const SlicePlane shown = panel_->planeWidget().plane();
    QVERIFY((shown.point - panel_->planePoint()).norm() < 1e-9);
    QVERIFY((shown.normal - panel_->planeNormal()).norm() < 1e-9);
  }

  void draggingThePlaneWidgetMovesTheSlice() {
    panel_->setAxisPreset(SliceAxis::Z);
    QVERIFY(panel_->waitForSlice());
    SceneView& view = views_->mapView();
    view.setCameraPreset(CameraPreset::Iso);
    const Aabb box = metricBoundsOf(map_a_->bounds(), map_a_->resolution());
    const Eigen::Vector3d extent = box.max - box.min;
    const double before = panel_->offset();
    int moved = 0;
    const auto counter =
        connect(&panel_->planeWidget(), &SlicePlaneWidget::planeMoved, this, [&moved] { ++moved; });
    // Grab the plane at a point away from its centre ball and normal arrow (and from the
    // outline's edges in front of it: the first of these points that takes the press), drag the
    // mouse up by 40 pixels with the left button.
    const std::pair<double, double> grabs[] = {{0.3, 0.0}, {0.0, 0.3}, {-0.3, 0.0}, {0.2, -0.2}};
    for (const auto& [fx, fy] : grabs) {
      const Eigen::Vector3d grab =
          panel_->planePoint() + Eigen::Vector3d(fx * extent.x(), fy * extent.y(), 0.0);
      vtkRenderer* renderer = view.renderer();
      renderer->SetWorldPoint(grab.x(), grab.y(), grab.z(), 1.0);
      renderer->WorldToDisplay();
      const int x = static_cast<int>(std::lround(renderer->GetDisplayPoint()[0]));
      const int y = static_cast<int>(std::lround(renderer->GetDisplayPoint()[1]));
      vtkRenderWindowInteractor* interactor = view.interactor();
      interactor->SetEventInformation(x, y);
      interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
      interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      for (int dy = 5; dy <= 40; dy += 5) {
        interactor->SetEventInformation(x, y + dy);
        interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
      }
      interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      if (moved > 0)
        break;
    }
    disconnect(counter);
    QVERIFY2(moved > 0, "the plane widget took none of the drags");
    QVERIFY(panel_->waitForSlice());
    QCOMPARE(panel_->planeNormal(), Eigen::Vector3d::UnitZ().eval());
    QVERIFY2(panel_->offset() > before + 0.05, "dragging the plane up raises it");
    QCOMPARE(panel_->planeWidget().plane().point, panel_->planePoint());
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
  }

  void burstOfRequestsEndsWithTheNewestPlane() {
    panel_->setAxisPreset(SliceAxis::Y);
    QVERIFY(panel_->waitForSlice());
    QSignalSpy shown(panel_.get(), &SlicePanel::sliceChanged);
    const double y0 = centreOf(*map_a_).y();
    for (int k = 0; k < 60; ++k)
      panel_->setOffset(y0 - 1.0 + k * 0.02);
    QVERIFY(panel_->waitForSlice());
    QCOMPARE(panel_->offset(), y0 - 1.0 + 59 * 0.02);
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
    QVERIFY2(shown.count() < 60, "requests that had not started were replaced");
    QVERIFY(shown.count() >= 1);
  }

  void newMapIsSlicedOnTheSamePlane() {
    const Eigen::Vector3d point = centreOf(*map_a_) + Eigen::Vector3d(0.0, 0.0, -0.3);
    const Eigen::Vector3d normal(0.2, 0.0, 1.0);
    panel_->setPlane(point, normal);
    QVERIFY(panel_->waitForSlice());
    const auto on_a = panel_->currentSlice();
    const std::set<vtkProp*> props = mapViewProps();
    session_->setMap(map_b_, "b.pvg");
    QVERIFY(panel_->waitForSlice());
    QCOMPARE(panel_->currentMap(), map_b_);
    QCOMPARE(panel_->planePoint(), point);
    QVERIFY((panel_->planeNormal() - normal.normalized()).norm() < 1e-15);
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_b_)));
    QVERIFY(!sameSlice(*panel_->currentSlice(), *on_a));
    QCOMPARE(views_->mapView().overlay("slice").slices.front().slice, panel_->currentSlice());
    QVERIFY(mapViewProps() != props);  // a new map is a new scene
  }

  void closingTheMapClearsTheSlice() {
    session_->setMap(nullptr, QString());
    QVERIFY(panel_->waitForSlice());
    QVERIFY(panel_->currentSlice() == nullptr);
    QVERIFY(view_2d_->slice() == nullptr);
    QVERIFY(views_->mapView().overlay("slice").slices.empty());
    QVERIFY(!panel_->planeWidget().isVisible());
    session_->setMap(map_a_, "a.pvg");
    QVERIFY(panel_->waitForSlice());
    QVERIFY(sameSlice(*panel_->currentSlice(), coreSlice(*map_a_)));
  }

  void sweepsStartTheSliceAtTheSensorsHeight() {
    // A session with sweeps: the first horizontal slice goes through the sensor, not the centre.
    WorkbenchSession session;
    RegistrationOptions options;
    options.occupancy.resolution = 0.10;
    options.evaluate_accuracy = false;
    options.schedule = {{0.10, 0.50, 30, 4000}};
    session.setRegistrationOptions(options);
    SideBySideView views(session);
    SliceView2D view_2d;
    session.setDataset(test::sampleDatasetPrefix(2), "box-room");
    session.runner().waitForFinished();
    QCoreApplication::processEvents();
    session.setCurrentStep(1);
    // The panel starts on a registered session at step 1: its first plane is that step's (a
    // panel that followed the registration could place it at either step's first map).
    SlicePanel panel(session, views, view_2d);
    QVERIFY(panel.waitForSlice());
    const auto sensorHeight = [&](int k) {
      const Cloud& cloud = *session.stopCloudWorld(k);
      double sum = 0.0;
      for (const Eigen::Vector3f& origin : cloud.origins)
        sum += origin.z();
      return sum / static_cast<double>(cloud.origins.size());
    };
    const double z = sensorHeight(1);
    // The sample's sensor: mounted at 0.4 m, its optical centre 4 cm out from the tilt axis.
    QVERIFY(z > 0.39 && z < 0.45);
    QCOMPARE(panel.planeNormal(), Eigen::Vector3d::UnitZ().eval());
    QVERIFY(std::abs(panel.planePoint().z() - z) < 1e-9);
    const Eigen::Vector3d centre = centreOf(*panel.currentMap());
    QVERIFY(std::abs(centre.z() - z) > 0.1);  // 0.436 against 0.550 m: not the centre
    QCOMPARE(panel.planePoint().x(), centre.x());
    QVERIFY(sameSlice(
        *panel.currentSlice(),
        sliceGrid(*panel.currentMap(), SlicePlane{panel.planePoint(), panel.planeNormal()})));
    // The plane stays when the step changes.
    const Eigen::Vector3d first = panel.planePoint();
    session.setCurrentStep(0);
    QVERIFY(panel.waitForSlice());
    QCOMPARE(panel.planePoint(), first);
    // The Z preset returns to the sensor; X keeps the centre along x.
    panel.setAxisPreset(SliceAxis::X);
    QCOMPARE(panel.planePoint().x(), centreOf(*panel.currentMap()).x());
    panel.setAxisPreset(SliceAxis::Z);
    QVERIFY(std::abs(panel.planePoint().z() - sensorHeight(0)) < 1e-9);
    QVERIFY(panel.waitForSlice());
  }

  void slicePlaneTextIsParsedAsByRender() {
    const SlicePlane plane = parseSlicePlane("4,3,0.3:0,0,2");
    QCOMPARE(plane.point, Eigen::Vector3d(4.0, 3.0, 0.3));
    QCOMPARE(plane.normal, Eigen::Vector3d(0.0, 0.0, 2.0));
    for (const char* bad :
         {"4,3,0.3", "4,3:0,0,1", "1,2,3:0,0,0", "1,2,x:0,0,1", "1,2,3:0,0,1,4"}) {
      QVERIFY_EXCEPTION_THROWN(parseSlicePlane(bad), InvalidArgument);
    }
    try {
      parseSlicePlane("1,2:0,0,1");
      QFAIL("no exception");
    } catch (const InvalidArgument& e) {
      QCOMPARE(QString(e.what()),
               QString("--slice point: expected 3 comma-separated numbers, found '1,2'"));
    }
  }
};

PVGRID_GUI_TEST_MAIN(TestSlicePanel)
#include "TestSlicePanel.moc"
