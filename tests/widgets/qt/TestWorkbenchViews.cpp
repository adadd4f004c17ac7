#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProgressDialog>
#include <QSignalSpy>
#include <QWheelEvent>
#include <QtTest>

#include "GuiTestMain.h"

#include <memory>

#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/registration/RegistrationSession.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/RegistrationPanel.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/StepperPanel.h"
#include "pvgrid/widgets/ThresholdPanel.h"
#include "pvgrid/widgets/WorkbenchSession.h"

#include <vtkRenderer.h>

using namespace pvgrid;
using namespace pvgrid::widgets;

/// The workbench's session, stepper, views and actions, driven through their entry points.
class TestWorkbenchViews : public QObject {
  Q_OBJECT
 private:
  QString sample_ = QString::fromStdString(test::sourcePath("sample_data/box-room"));
  std::unique_ptr<WorkbenchSession> session_;
  std::unique_ptr<SideBySideView> views_;
  std::unique_ptr<StepperPanel> stepper_;
  std::unique_ptr<ThresholdPanel> threshold_;
  Dataset reference_;

  /// Options of the test's registration: 10 cm keeps the suite quick on 2 cores.
  static RegistrationOptions testOptions() {
    RegistrationOptions options;
    options.occupancy.resolution = 0.10;
    options.evaluate_accuracy = false;
    return options;
  }

  /// Cells of `grid` with p in `range` (the rule the map view draws by).
  static std::size_t cellsIn(const VoxelGrid& grid, const ProbabilityRange& range) {
    std::size_t n = 0;
    grid.forEachCell([&](const VoxelKey&, float l) {
      if (range.contains(probabilityOf(l, grid.options().tau)))
        ++n;
    });
    return n;
  }

 private slots:
  void initTestCase() {
    reference_ = loadDataset(sample_.toStdString());
    session_ = std::make_unique<WorkbenchSession>();
    session_->setRegistrationOptions(testOptions());
    views_ = std::make_unique<SideBySideView>(*session_);
    threshold_ = std::make_unique<ThresholdPanel>(*session_, *views_);
    views_->resize(800, 400);
    views_->show();
    stepper_ = std::make_unique<StepperPanel>(*session_);
    QVERIFY(QTest::qWaitForWindowExposed(views_.get()));
  }

  void openingTheSampleRegistersEveryStepFollowingIt() {
    QCOMPARE(OpenAction::openBlocking(*session_, sample_), QString());
    QCOMPARE(session_->stepCount(), static_cast<int>(reference_.stops.size()));
    session_->runner().waitForFinished();
    QCOMPARE(session_->completedSteps(), session_->stepCount());
    QCOMPARE(session_->currentStep(), session_->stepCount() - 1);
    QCOMPARE(session_->result(0)->record.filter, std::string("rbf"));
  }

  void steppingShowsThatStopsCloud() {
    stepper_->first();
    QCOMPARE(session_->currentStep(), 0);
    QCOMPARE(views_->cloudView().pointCount(), reference_.stopCloud(0).hitCount());
    stepper_->next();
    stepper_->next();
    QCOMPARE(session_->currentStep(), 2);
    QCOMPARE(views_->cloudView().pointCount(), reference_.stopCloud(2).hitCount());
    stepper_->previous();
    QCOMPARE(session_->currentStep(), 1);
    QCOMPARE(views_->cloudView().pointCount(), reference_.stopCloud(1).hitCount());
  }

  void everyStopsCloudSharesOneHeightScale() {
    // The scale spans the occupied cells of the last map (floor to ceiling of the room), so a
    // height has the same colour at every step.
    const SceneSpec first = views_->cloudScene(0);
    const SceneSpec last = views_->cloudScene(session_->stepCount() - 1);
    QCOMPARE(first.clouds.size(), std::size_t(1));
    QVERIFY(first.clouds.front().color_range.has_value());
    QVERIFY(first.clouds.front().color_range == last.clouds.front().color_range);
    const auto [lo, hi] = *first.clouds.front().color_range;
    const VoxelGrid& map = *session_->mapAfter(session_->stepCount() - 1);
    double z_min = 1e9;
    double z_max = -1e9;
    map.forEachCell([&](const VoxelKey& key, float l) {
      if (l > 0.0f) {
        z_min = std::min(z_min, map.centerOf(key).z());
        z_max = std::max(z_max, map.centerOf(key).z());
      }
    });
    QCOMPARE(lo, z_min - 0.5 * map.resolution());
    QCOMPARE(hi, z_max + 0.5 * map.resolution());
    QVERIFY(lo < 0.1 && hi > 2.4);  // the room: 0 to 2.6 m
    // Hiding the ceiling cuts the scale there.
    views_->setMaxHeight(2.0);
    QCOMPARE(views_->cloudScene(0).clouds.front().color_range->second, 2.0);
    views_->setMaxHeight(std::nullopt);
  }

  void mapViewShowsTheOccupiedCellsOfTheMapAfterTheStep() {
    session_->setCurrentStep(3);
    const VoxelGrid& map = *session_->mapAfter(3);
    QCOMPARE(views_->shownCellCount(), map.counts().occupied);
    QVERIFY(map.counts().occupied > 1000);
    QVERIFY(map.counts().observed() < session_->mapAfter(7)->counts().observed());
  }

  void scrubbingBackGivesTheCellsOfAFreshRunToThatStep() {
    session_->setCurrentStep(7);
    session_->setCurrentStep(2);
    RegistrationSession fresh(std::make_shared<const Dataset>(reference_), testOptions());
    fresh.runTo(2);
    const VoxelGrid& expected = fresh.currentMap();
    const VoxelGrid& shown = *session_->mapAfter(2);
    QCOMPARE(shown.counts().occupied, expected.counts().occupied);
    QCOMPARE(shown.counts().free, expected.counts().free);
    std::size_t differing = 0;
    expected.forEachCell([&](const VoxelKey& key, float l) {
      if (shown.cell(key).log_odds != l)
        ++differing;
    });
    QCOMPARE(differing, std::size_t(0));
  }

  void thresholdChangesTheShownCellsToTheCoresCount() {
    session_->setCurrentStep(5);
    const VoxelGrid& map = *session_->mapAfter(5);
    ProbabilityRange range;
    range.min = 0.7;
    range.max = 1.0;
    threshold_->setRange(range.min, range.max);
    QCOMPARE(views_->shownCellCount(), cellsIn(map, range));
    range.min = 0.0;
    range.max = 0.3;
    threshold_->setRange(range.min, range.max);
    QCOMPARE(views_->shownCellCount(), cellsIn(map, range));
    QVERIFY(views_->shownCellCount() > map.counts().occupied);
    threshold_->setRange(0.5, 1.0);
    QCOMPARE(views_->shownCellCount(), map.counts().occupied);
  }

  void typedThresholdValuesAreTakenWhole() {
    // Typing "0.1" used to apply "0", then rewrite the box's text, at every keystroke.
    session_->setCurrentStep(5);
    const QList<QDoubleSpinBox*> boxes = threshold_->findChildren<QDoubleSpinBox*>();
    QCOMPARE(boxes.size(), 2);
    QDoubleSpinBox* min_box = boxes[0];
    QDoubleSpinBox* max_box = boxes[1];
    QSignalSpy shown(views_.get(), &SideBySideView::shown);
    const auto type = [](QDoubleSpinBox* box, const QString& text) {
      box->setFocus();
      box->selectAll();
      QTest::keyClicks(box, text);
      QTest::keyClick(box, Qt::Key_Return);
    };
    type(min_box, "0.1");
    type(max_box, "0.97");
    QCOMPARE(views_->threshold().min, 0.1);
    QCOMPARE(views_->threshold().max, 0.97);
    QCOMPARE(min_box->value(), 0.1);
    QCOMPARE(max_box->value(), 0.97);
    // The status bar's count follows the views' redraws.
    QVERIFY(shown.count() >= 2);
    QCOMPARE(views_->shownCellCount(), cellsIn(*session_->mapAfter(5), views_->threshold()));
    // A height limit (the hidden ceiling) changes the panel's count too, not only the views'.
    views_->setMaxHeight(1.0);
    const QString shown_text = QString::number(views_->shownCellCount()) + " cells shown";
    bool panel_follows = false;
    for (QLabel* label : threshold_->findChildren<QLabel*>())
      panel_follows |= label->text().startsWith(shown_text);
    QVERIFY2(panel_follows, qPrintable(shown_text));
    views_->setMaxHeight(std::nullopt);
    threshold_->setRange(0.5, 1.0);
  }

  void enterInAValueBoxGivesTheKeysBackToTheWindow() {
    // After typing a threshold and Enter, Home / End / comma / period must step again.
    threshold_->show();
    QVERIFY(QTest::qWaitForWindowExposed(threshold_.get()));
    threshold_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(threshold_.get()));
    QDoubleSpinBox* min_box = threshold_->findChildren<QDoubleSpinBox*>().at(0);
    min_box->setFocus();
    QTRY_VERIFY(min_box->hasFocus());
    min_box->selectAll();
    QTest::keyClicks(min_box, "0.6");
    // A window shortcut on comma, as the Step menu's Previous: the box must not keep the key.
    QAction first_step(threshold_.get());
    first_step.setShortcut(QKeySequence(Qt::Key_Comma));
    threshold_->addAction(&first_step);
    QSignalSpy stepped(&first_step, &QAction::triggered);
    const auto pressComma = [&] {  // as a key press arrives: at the focus widget, if any
      QWidget* focus = QApplication::focusWidget();
      QTest::keyClick(focus ? focus : threshold_.get(), Qt::Key_Comma);
    };
    pressComma();
    QCOMPARE(stepped.count(), 0);  // while typing, a comma is text for the box
    QTest::keyClick(min_box, Qt::Key_Return);
    QCOMPARE(views_->threshold().min, 0.6);
    QVERIFY(!min_box->hasFocus());
    pressComma();
    QCOMPARE(stepped.count(), 1);
    threshold_->removeAction(&first_step);
    threshold_->setRange(0.5, 1.0);
    threshold_->hide();
  }

  void wheelOverAnUnfocusedValueBoxLeavesItsValue() {
    QDoubleSpinBox* min_box = threshold_->findChildren<QDoubleSpinBox*>().at(0);
    min_box->clearFocus();
    const double before = min_box->value();
    QWheelEvent wheel(QPointF(5, 5), min_box->mapToGlobal(QPoint(5, 5)), QPoint(0, 120),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(min_box, &wheel);
    QCOMPARE(min_box->value(), before);
  }

  void registrationPanelSetsTheMatchingCost() {
    // The panel offers the matcher's costs, as pvgrid build --method.
    RegistrationPanel panel(*session_);
    QComboBox* method = nullptr;
    for (QComboBox* box : panel.findChildren<QComboBox*>()) {
      if (box->findText("point-to-plane") >= 0)
        method = box;
    }
    QVERIFY(method != nullptr);
    QCOMPARE(method->currentText(), QString("gicp"));  // the session's default
    method->setCurrentText("point-to-plane");
    QCOMPARE(panel.options().matcher.method, MatchMethod::PointToPlane);
    RegistrationOptions o = panel.options();
    o.matcher.method = MatchMethod::PointToPoint;
    panel.setOptions(o);
    QCOMPARE(method->currentText(), QString("point-to-point"));
  }

  void registrationPanelShowsAMapFilesOwnOptionsOnly() {
    // A map file stores its occupancy options but no pose filter or matching method: the
    // read-only panel shows the map's resolution and no filter or method (not the defaults).
    WorkbenchSession map_only;
    RegistrationPanel panel(map_only);
    map_only.setMap(session_->mapAfter(0), "map.pvg");
    QApplication::processEvents();
    int blank_boxes = 0;
    for (QComboBox* box : panel.findChildren<QComboBox*>()) {
      QVERIFY(!box->isEnabled());
      if (box->findText("rbf") >= 0 || box->findText("gicp") >= 0) {
        QCOMPARE(box->currentIndex(), -1);
        ++blank_boxes;
      }
    }
    QCOMPARE(blank_boxes, 2);
    bool resolution_shown = false;
    for (QDoubleSpinBox* box : panel.findChildren<QDoubleSpinBox*>())
      resolution_shown = resolution_shown || box->value() == session_->mapAfter(0)->resolution();
    QVERIFY(resolution_shown);
  }
  void registrationPanelSetsTheFloorsAndTheMatchRange() {
    // As pvgrid build --odometry-floor, --measurement-floor and --match-max-range.
    RegistrationPanel panel(*session_);
    const RegistrationOptions defaults;
    const RegistrationOptions shown = panel.options();
    QCOMPARE(shown.filter_options.measurement_floor_translation,
             defaults.filter_options.measurement_floor_translation);
    QVERIFY(std::abs(shown.filter_options.odometry_floor_rotation -
                     defaults.filter_options.odometry_floor_rotation) < 1e-9);
    QCOMPARE(shown.match_max_range, defaults.match_max_range);
    RegistrationOptions o = shown;
    o.filter_options.odometry_floor_translation = 0.0001;
    o.filter_options.odometry_floor_rotation = 1e-4;  // the simulator's: 0.00573 deg
    o.filter_options.measurement_floor_translation = 0.0003;
    o.filter_options.measurement_floor_rotation = degToRad(0.002);
    o.match_max_range = 7.5;
    panel.setOptions(o);
    const RegistrationOptions back = panel.options();
    QCOMPARE(back.filter_options.odometry_floor_translation, 0.0001);
    QVERIFY(std::abs(back.filter_options.odometry_floor_rotation - 1e-4) < 1e-8);  // 5 decimals
    QCOMPARE(back.filter_options.measurement_floor_translation, 0.0003);
    QVERIFY(std::abs(back.filter_options.measurement_floor_rotation - degToRad(0.002)) < 1e-12);
    QCOMPARE(back.match_max_range, 7.5);
  }

  void rerunFromAStepReplacesTheLaterSteps() {
    RegistrationOptions odometry = testOptions();
    odometry.filter = "odometry";
    session_->setRegistrationOptions(odometry);
    session_->setCurrentStep(4);
    session_->rerunFrom(4);
    session_->runner().waitForFinished();
    QCOMPARE(session_->completedSteps(), session_->stepCount());
    QCOMPARE(session_->result(3)->record.filter, std::string("rbf"));
    QCOMPARE(session_->result(4)->record.filter, std::string("odometry"));
    QCOMPARE(session_->result(7)->record.filter, std::string("odometry"));
    session_->setRegistrationOptions(testOptions());
  }

  void cancelStopsARunWithinASecondAndKeepsTheCompletedSteps() {
    session_->rerunFrom(0);
    QTRY_VERIFY_WITH_TIMEOUT(session_->completedSteps() >= 1, 60000);
    QElapsedTimer timer;
    timer.start();
    session_->runner().cancel();
    session_->runner().waitForFinished();
    QVERIFY2(timer.elapsed() < 1000, "cancel stops the run within a second");
    const int done = session_->completedSteps();
    QVERIFY(done >= 1);
    for (int k = 0; k < done; ++k)
      QVERIFY(session_->mapAfter(k) != nullptr);
    QVERIFY(session_->mapAfter(done) == nullptr);
    session_->rerunFrom(done);
    session_->runner().waitForFinished();
    QCOMPARE(session_->completedSteps(), session_->stepCount());
  }

  void cameraPresetsFitBothViewsDataLeftOfTheScalarBar() {
    session_->setCurrentStep(session_->stepCount() - 1);
    // Both views' data (the cloud of the stop and the map) inside the map view, left of its
    // scalar bar (the right 16 %), for every preset and for a narrow and a wide view.
    const auto insideTheView = [this](const char* what) {
      Aabb both = views_->cloudView().dataBounds();
      both.extend(views_->mapView().dataBounds());
      QVERIFY(!both.isEmpty());
      vtkRenderer* renderer = views_->mapView().renderer();
      const int* size = renderer->GetSize();
      for (int corner = 0; corner < 8; ++corner) {
        renderer->SetWorldPoint((corner & 1) ? both.max.x() : both.min.x(),
                                (corner & 2) ? both.max.y() : both.min.y(),
                                (corner & 4) ? both.max.z() : both.min.z(), 1.0);
        renderer->WorldToDisplay();
        const double* d = renderer->GetDisplayPoint();
        QVERIFY2(d[0] >= 0.0 && d[0] <= 0.84 * size[0] && d[1] >= 0.0 && d[1] <= size[1],
                 qPrintable(QString("%1: corner %2 at (%3, %4) in %5 x %6")
                                .arg(what)
                                .arg(corner)
                                .arg(d[0])
                                .arg(d[1])
                                .arg(size[0])
                                .arg(size[1])));
      }
    };
    for (CameraPreset preset :
         {CameraPreset::Top, CameraPreset::Front, CameraPreset::Side, CameraPreset::Iso}) {
      views_->setCameraPreset(preset);
      insideTheView(cameraPresetName(preset));
    }
    // A new size (a dock dragged, the window laid out) fits again while the camera is untouched.
    views_->setCameraPreset(CameraPreset::Top);
    views_->resize(500, 700);
    QCoreApplication::processEvents();
    insideTheView("top, after a resize to 500 x 700");
    views_->resize(800, 400);
    QCoreApplication::processEvents();
    insideTheView("top, back at 800 x 400");
  }

  void steppingStaysInsideTheTimeline() {
    stepper_->last();
    stepper_->next();
    QCOMPARE(session_->currentStep(), session_->stepCount() - 1);
    stepper_->first();
    stepper_->previous();
    QCOMPARE(session_->currentStep(), 0);
  }

  void playingAdvancesAndStopsAtTheEnd() {
    stepper_->first();
    stepper_->setSpeed(30);
    stepper_->setPlaying(true);
    QTRY_COMPARE_WITH_TIMEOUT(session_->currentStep(), session_->stepCount() - 1, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(!stepper_->isPlaying(), 5000);
  }

  void brokenFileKeepsThePreviousDataset() {
    const int steps = session_->stepCount();
    const QString broken = QString::fromStdString(test::sourcePath("tests/data/broken"));
    const QString missing = broken + "/does-not-exist.pcd";
    const QString error = OpenAction::openBlocking(*session_, missing);
    QVERIFY(!error.isEmpty());
    QVERIFY2(error.contains("does-not-exist.pcd"), qPrintable(error));
    QCOMPARE(session_->stepCount(), steps);
    QCOMPARE(session_->path(), sample_);
  }

  void anOpenErrorIsReportedWithTheProgressDialogClosed() {
    // The error box used to open while the window-modal progress dialog was still shown: the
    // dialog stayed on top of it and held its input until cancelled.
    QWidget parent;
    parent.show();
    OpenAction action(*session_, &parent);
    bool reported = false;
    action.report_error = [&](const QString& message) {
      reported = true;
      QVERIFY2(message.contains("truncated"), qPrintable(message));
      // As the error box's own event loop would: the dialog must not come back meanwhile.
      QTest::qWait(1500);
      for (QProgressDialog* dialog : parent.findChildren<QProgressDialog*>())
        QVERIFY(!dialog->isVisible());
    };
    const QString dir = QString::fromStdString(test::temporaryDirectory("open-error"));
    const QString truncated = dir + "/truncated.csv";
    QFile::remove(truncated);
    {
      QFile in(sample_ + "/stop_00.csv");
      QVERIFY(in.open(QIODevice::ReadOnly));
      QFile out(truncated);
      QVERIFY(out.open(QIODevice::WriteOnly));
      out.write(in.read(300000));
    }
    const int steps = session_->stepCount();
    QSignalSpy finished(&action, &OpenAction::finished);
    action.open(truncated);
    // As after 300 ms of a slow load: the progress dialog is up when the error comes.
    const QList<QProgressDialog*> dialogs = parent.findChildren<QProgressDialog*>();
    QCOMPARE(dialogs.size(), 1);
    dialogs.front()->show();
    QVERIFY(finished.wait(30000));
    QVERIFY(reported);
    QCOMPARE(finished.front().front().toBool(), false);
    QCOMPARE(session_->stepCount(), steps);
    QCOMPARE(session_->path(), sample_);
  }

  void windowScreenshotIsWrittenAsPng() {
    const QString dir = QString::fromStdString(test::temporaryDirectory("workbench-shot"));
    const QString path = dir + "/views.png";
    QCOMPARE(saveWindowScreenshot(*views_, path, 1.0), QString());
    const QImage image(path);
    QCOMPARE(image.size(), views_->size());
    // The views draw points on white: a fair share of pixels is not background.
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 4) {
      for (int x = 0; x < image.width(); x += 4) {
        if (image.pixelColor(x, y) != QColor(Qt::white))
          ++coloured;
      }
    }
    QVERIFY2(coloured > image.width() * image.height() / 16 / 50, "the screenshot looks empty");
    const QString scaled = dir + "/views-2x.png";
    QCOMPARE(saveWindowScreenshot(*views_, scaled, 2.0), QString());
    QCOMPARE(QImage(scaled).size(), views_->size() * 2);
  }
};

PVGRID_GUI_TEST_MAIN(TestWorkbenchViews)
#include "TestWorkbenchViews.moc"
