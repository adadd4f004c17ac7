#include <QApplication>
#include <QClipboard>
#include <QElapsedTimer>
#include <QTableView>
#include <QtTest>

#include "GuiTestMain.h"

#include <cmath>
#include <memory>

#include "SampleDataset.h"
#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/pose/PoseDegrees.h"
#include "pvgrid/registration/StepRecord.h"
#include "pvgrid/widgets/PlotsPanel.h"
#include "pvgrid/widgets/PoseTableModel.h"
#include "pvgrid/widgets/PosesPanel.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace pvgrid;
using namespace pvgrid::widgets;
using Chart = PlotsPanel::Chart;

/// The poses table and the plots after registering the first stops of the sample box room.
class TestPosesPlots : public QObject {
  Q_OBJECT
 private:
  static constexpr int kStops = 4;
  std::unique_ptr<WorkbenchSession> session_;
  std::unique_ptr<PosesPanel> poses_;
  std::unique_ptr<PlotsPanel> plots_;
  QVector<QPointF> rbf_error_;

  /// 10 cm and the first four stops keep the test quick; accuracy on for the F1 column.
  static RegistrationOptions testOptions(const std::string& filter = "rbf") {
    RegistrationOptions options;
    options.occupancy.resolution = 0.10;
    options.filter = filter;
    options.evaluate_accuracy = true;
    return options;
  }

  const StepRecord& record(int k) const { return session_->result(k)->record; }
  const PoseTableModel& model() const { return poses_->model(); }
  double cell(int row, PoseColumn column) const { return model().value(row, column).toDouble(); }

  /// The table's pose of row k equals the record's posterior under R = Rz(yaw) Ry(pitch) Rx(roll).
  void checkPoseRow(int k) const {
    const Pose& mean = record(k).posterior.mean;
    const double roll = degToRad(cell(k, PoseColumn::Roll));
    const double pitch = degToRad(cell(k, PoseColumn::Pitch));
    const double yaw = degToRad(cell(k, PoseColumn::Yaw));
    const Eigen::Matrix3d r = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    QVERIFY((r - mean.orientation.toRotationMatrix()).norm() < 1e-9);
    QCOMPARE(cell(k, PoseColumn::X), mean.position.x());
    QCOMPARE(cell(k, PoseColumn::Y), mean.position.y());
    QCOMPARE(cell(k, PoseColumn::Z), mean.position.z());
    const Vector6d s = record(k).posterior.sigmas();
    QCOMPARE(cell(k, PoseColumn::SigmaX), s[0]);
    QCOMPARE(cell(k, PoseColumn::SigmaYaw), radToDeg(s[5]));
  }

 private slots:
  void initTestCase() {
    session_ = std::make_unique<WorkbenchSession>();
    session_->setRegistrationOptions(testOptions());
    poses_ = std::make_unique<PosesPanel>(*session_);
    plots_ = std::make_unique<PlotsPanel>(*session_);
    poses_->resize(900, 300);
    plots_->resize(700, 400);
    poses_->show();
    plots_->show();
    QVERIFY(QTest::qWaitForWindowExposed(plots_.get()));
    QElapsedTimer timer;
    timer.start();
    session_->setDataset(test::sampleDatasetPrefix(kStops), "box-room");
    session_->runner().waitForFinished();
    qInfo("registered %d stops in %lld ms", kStops, static_cast<long long>(timer.elapsed()));
    QCOMPARE(session_->completedSteps(), kStops);
  }

  void tableHasOneRowPerStepWithTheRecordsFigures() {
    QCOMPARE(model().rowCount(), kStops);
    QCOMPARE(model().columnCount(), static_cast<int>(PoseColumn::Count));
    for (int k = 0; k < kStops; ++k) {
      const StepRecord& r = record(k);
      QCOMPARE(model().value(k, PoseColumn::Stop).toInt(), r.stop);
      QCOMPARE(model().value(k, PoseColumn::Filter).toString(), QString("rbf"));
      checkPoseRow(k);
      QCOMPARE(cell(k, PoseColumn::StepMs), r.timings.step_ms);
      QCOMPARE(cell(k, PoseColumn::MatchingMs), r.timings.matching_ms);
      QCOMPARE(cell(k, PoseColumn::IntegrationMs), r.timings.integration_ms);
      QCOMPARE(model().value(k, PoseColumn::OccupiedCells).toULongLong(),
               static_cast<qulonglong>(r.cells.occupied));
      QCOMPARE(model().value(k, PoseColumn::FellBackToPrior).toBool(), !r.measurement_used);
      QCOMPARE(cell(k, PoseColumn::PoseErrorMm), 1000.0 * r.pose_error->translation_m);
      QCOMPARE(cell(k, PoseColumn::F1), r.accuracy->f1);
    }
    // Stop 0 has no map to match against; the later stops were matched.
    QVERIFY(!model().value(0, PoseColumn::Fitness).isValid());
    for (int k = 1; k < kStops; ++k) {
      QVERIFY(record(k).match.attempted);
      QCOMPARE(cell(k, PoseColumn::Fitness), record(k).match.fitness);
      QCOMPARE(cell(k, PoseColumn::InlierPercent), 100.0 * record(k).match.inlier_share);
      QCOMPARE(model().value(k, PoseColumn::Iterations).toInt(), record(k).match.iterations);
    }
    // The degrees are the CLI's (`pvgrid build --json`'s "pose").
    const Vector6d cli = poseInDegrees(record(2).posterior.mean);
    QCOMPARE(cell(2, PoseColumn::Yaw), cli[5]);
    QCOMPARE(model().text(2, PoseColumn::X), QString::number(cli[0], 'f', 3));
  }

  void groundTruthColumnsShowOnlyWhenAStepHasThem() {
    QVERIFY(model().isColumnAvailable(PoseColumn::PoseErrorMm));
    QVERIFY(!poses_->view().isColumnHidden(static_cast<int>(PoseColumn::PoseErrorMm)));
    QVERIFY(!poses_->view().isColumnHidden(static_cast<int>(PoseColumn::F1)));
    WorkbenchSession map_only;
    PosesPanel panel(map_only);
    map_only.setMap(session_->mapAfter(kStops - 1), "map.pvg");
    QCOMPARE(panel.model().rowCount(), 0);
    QVERIFY(panel.view().isColumnHidden(static_cast<int>(PoseColumn::PoseErrorMm)));
    QVERIFY(panel.view().isColumnHidden(static_cast<int>(PoseColumn::F1)));
    QVERIFY(!panel.view().isColumnHidden(static_cast<int>(PoseColumn::Yaw)));
  }

  void plotsHaveOnePointPerStepWithTheRecordsValues() {
    const QVector<QPointF> matching = plots_->seriesPoints(Chart::Runtime, "matching");
    const QVector<QPointF> gradient = plots_->seriesPoints(Chart::Runtime, "gradient");
    const QVector<QPointF> target = plots_->seriesPoints(Chart::Runtime, "target");
    const QVector<QPointF> f1 = plots_->seriesPoints(Chart::Accuracy, "F1");
    const QVector<QPointF> recall = plots_->seriesPoints(Chart::Accuracy, "recall");
    const QVector<QPointF> ratio = plots_->seriesPoints(Chart::Compression, "log10(points / cell)");
    rbf_error_ = plots_->seriesPoints(Chart::PoseError, "rbf [mm]");
    const QVector<QPointF> rbf_deg = plots_->seriesPoints(Chart::PoseError, "rbf [deg]");
    const QVector<QPointF>* all[] = {&matching, &gradient, &target,     &f1,
                                     &recall,   &ratio,    &rbf_error_, &rbf_deg};
    for (const QVector<QPointF>* series : all)
      QCOMPARE(series->size(), kStops);
    double runtime_max = 0.0;
    for (int k = 0; k < kStops; ++k) {
      const StepRecord& r = record(k);
      QCOMPARE(matching[k], QPointF(k, r.timings.matching_ms));
      QCOMPARE(gradient[k], QPointF(k, r.timings.gradient_ms));
      QCOMPARE(target[k], QPointF(k, r.timings.target_ms));
      QCOMPARE(f1[k], QPointF(k, r.accuracy->f1));
      QCOMPARE(recall[k], QPointF(k, r.accuracy->recall));
      QCOMPARE(ratio[k], QPointF(k, r.compression.log10_ratio));
      QCOMPARE(rbf_error_[k], QPointF(k, 1000.0 * r.pose_error->translation_m));
      QCOMPARE(rbf_deg[k], QPointF(k, r.pose_error->rotation_deg));
      const StepTimings& t = r.timings;
      runtime_max = std::max(runtime_max, t.conversion_ms + t.matching_ms + t.fusion_ms +
                                              t.integration_ms + t.gradient_ms + t.target_ms);
    }
    // The axes follow the data: every step and the tallest stacked bar fit.
    QCOMPARE(plots_->axisRange(Chart::Runtime, Qt::Horizontal), QPointF(-0.5, kStops - 0.5));
    const QPointF runtime_y = plots_->axisRange(Chart::Runtime, Qt::Vertical);
    // The top is rounded to nice numbers over 4 tick intervals (QValueAxis::applyNiceNumbers):
    // 1.1 x 1,903 ms gave 4,000 ms, so it may reach about 4.4 times the tallest bar.
    QVERIFY2(runtime_y.y() >= runtime_max && runtime_y.y() < 5.0 * runtime_max,
             qPrintable(QString("axis top %1 ms for a tallest bar of %2 ms")
                            .arg(runtime_y.y())
                            .arg(runtime_max)));
    // The compression axis holds every point (it goes below 0 when a map has more occupied
    // cells than raw points).
    const QPointF compression_y = plots_->axisRange(Chart::Compression, Qt::Vertical);
    for (const QPointF& p : ratio)
      QVERIFY(p.y() >= compression_y.x() && p.y() <= compression_y.y());
    QCOMPARE(plots_->seriesNames(Chart::PoseError), QStringList({"rbf [mm]", "rbf [deg]"}));
    for (const Chart chart : {Chart::Runtime, Chart::PoseError, Chart::Accuracy})
      QCOMPARE(plots_->markerStep(chart), double(session_->currentStep()));
  }

  void selectingARowGoesToThatStepAndHighlightsIt() {
    poses_->selectRows(1, 2);
    QCOMPARE(session_->currentStep(), 1);
    QVERIFY(model().data(model().index(1, 0), Qt::BackgroundRole).isValid());
    QVERIFY(!model().data(model().index(3, 0), Qt::BackgroundRole).isValid());
    QCOMPARE(plots_->markerStep(Chart::Compression), 1.0);
    session_->setCurrentStep(3);
    QVERIFY(model().data(model().index(3, 0), Qt::BackgroundRole).isValid());
    QVERIFY(!model().data(model().index(1, 0), Qt::BackgroundRole).isValid());
    QCOMPARE(plots_->markerStep(Chart::Runtime), 3.0);
  }

  void copyingGivesTheSelectedRowsAsTabAndCommaSeparatedText() {
    poses_->selectRows(1, 2);
    const QStringList lines = poses_->selectionText('\t').trimmed().split('\n');
    QCOMPARE(lines.size(), 3);
    const QStringList header = lines[0].split('\t');
    QCOMPARE(header.value(0), QString("stop"));
    const int yaw = header.indexOf("yaw [deg]");
    QVERIFY(yaw > 0);
    for (int row = 1; row <= 2; ++row) {
      const QStringList fields = lines[row].split('\t');
      QCOMPARE(fields.size(), header.size());
      QCOMPARE(fields[0].toInt(), row);
      QVERIFY(std::abs(fields[yaw].toDouble() - poseInDegrees(record(row).posterior.mean)[5]) <
              1e-9);
    }
    QCOMPARE(poses_->selectionText(',').split('\n').value(0).split(',').size(), header.size());
    poses_->copySelection();
    QCOMPARE(QApplication::clipboard()->text(), poses_->selectionText('\t'));
  }

  void ctrlCInTheTableCopiesTheSelectedRows() {
    poses_->selectRows(0, 1);
    QApplication::clipboard()->clear();
    poses_->activateWindow();
    if (!QTest::qWaitForWindowActive(poses_.get()))
      QSKIP("the X server gave the table no active window: keyboard shortcuts do not arrive");
    QTest::keyClick(poses_->view().viewport(), Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(QApplication::clipboard()->text(), poses_->selectionText('\t'));
    QCOMPARE(QApplication::clipboard()->text().count('\n'), 3);
  }

  void rerunningWithBrfKeepsTheRbfErrorSeriesAndAddsABrfOne() {
    const int from = 2;
    session_->setRegistrationOptions(testOptions("brf"));
    session_->setCurrentStep(from);
    session_->rerunFrom(from);
    session_->runner().waitForFinished();
    QCOMPARE(session_->completedSteps(), kStops);
    // The table's rows from `from` on are the new steps.
    QCOMPARE(model().rowCount(), kStops);
    QCOMPARE(model().value(from - 1, PoseColumn::Filter).toString(), QString("rbf"));
    for (int k = from; k < kStops; ++k) {
      QCOMPARE(model().value(k, PoseColumn::Filter).toString(), QString("brf"));
      checkPoseRow(k);
      QCOMPARE(cell(k, PoseColumn::StepMs), record(k).timings.step_ms);
    }
    QCOMPARE(plots_->seriesNames(Chart::PoseError),
             QStringList({"rbf [mm]", "rbf [deg]", "brf [mm]", "brf [deg]"}));
    QCOMPARE(plots_->seriesPoints(Chart::PoseError, "rbf [mm]"), rbf_error_);
    const QVector<QPointF> brf = plots_->seriesPoints(Chart::PoseError, "brf [mm]");
    QCOMPARE(brf.size(), kStops - from);
    for (int i = 0; i < brf.size(); ++i)
      QCOMPARE(brf[i], QPointF(from + i, 1000.0 * record(from + i).pose_error->translation_m));
    // The per-step charts show the session as it stands: one point per step.
    const QVector<QPointF> step_fusion = plots_->seriesPoints(Chart::Runtime, "fusion");
    QCOMPARE(step_fusion.size(), kStops);
    QCOMPARE(step_fusion[kStops - 1].y(), record(kStops - 1).timings.fusion_ms);
  }

  void openingAnotherDatasetClearsTheRowsAndTheComparison() {
    session_->setMap(session_->mapAfter(kStops - 1), "map.pvg");
    QCOMPARE(model().rowCount(), 0);
    QVERIFY(plots_->seriesNames(Chart::PoseError).isEmpty());
    QVERIFY(plots_->seriesPoints(Chart::Runtime, "matching").isEmpty());
    QCOMPARE(plots_->markerStep(Chart::Runtime), -1.0);
  }
};

PVGRID_GUI_TEST_MAIN(TestPosesPlots)
#include "TestPosesPlots.moc"
