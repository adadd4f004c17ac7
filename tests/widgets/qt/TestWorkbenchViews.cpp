#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QtTest>

#include <memory>

#include "TestData.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/ScreenshotAction.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/StepperPanel.h"
#include "pvgrid/widgets/WorkbenchSession.h"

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
  Dataset reference_;

 private slots:
  void initTestCase() {
    reference_ = loadDataset(sample_.toStdString());
    session_ = std::make_unique<WorkbenchSession>();
    views_ = std::make_unique<SideBySideView>(*session_);
    views_->resize(800, 400);
    views_->show();
    stepper_ = std::make_unique<StepperPanel>(*session_);
    QVERIFY(QTest::qWaitForWindowExposed(views_.get()));
  }

  void openingTheSampleShowsItsLastStep() {
    QCOMPARE(OpenAction::openBlocking(*session_, sample_), QString());
    QCOMPARE(session_->stepCount(), static_cast<int>(reference_.stops.size()));
    QCOMPARE(session_->currentStep(), session_->stepCount() - 1);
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

  void mapViewHoldsEveryStopUpToTheCurrentOne() {
    session_->setCurrentStep(3);
    std::size_t expected = 0;
    for (int k = 0; k <= 3; ++k)
      expected += reference_.stopCloud(k).hitCount();
    QCOMPARE(views_->mapView().pointCount(), expected);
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

int main(int argc, char** argv) {
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("pvgrid-tests");
  TestWorkbenchViews test;
  return QTest::qExec(&test, argc, argv);
}
#include "TestWorkbenchViews.moc"
