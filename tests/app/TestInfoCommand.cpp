#include <QJsonArray>
#include <QtTest>

#include "RunPvgrid.h"
#include "TestData.h"

using pvgrid::test::CliRun;
using pvgrid::test::runPvgrid;

namespace {

QJsonObject infoJson(const QString& path) {
  const CliRun run = runPvgrid({"info", path, "--json"});
  if (run.exit_code != 0)
    qWarning("%s", qPrintable(run.err));
  return QJsonDocument::fromJson(run.out.toUtf8()).object();
}

}  // namespace

/// `pvgrid info`: what an input holds, as text and as the JSON contract of docs/cli.md.
class TestInfoCommand : public QObject {
  Q_OBJECT
 private slots:
  void realThreeDtkScansHaveThreeStopsWithTheirPointCounts() {
    const std::string folder = pvgrid::test::realDataPath("3dtk-nodding-laser");
    if (folder.empty())
      QSKIP("../shared/realdata is not beside the repository");
    const QJsonObject info = infoJson(QString::fromStdString(folder));
    QCOMPARE(info["kind"].toString(), QString("3dtk"));
    QCOMPARE(info["stops"].toInt(), 3);
    // Valid returns per scan of 81,360: no-return (3276.7 cm) and near readings excluded.
    const QJsonArray per_stop = info["points_per_stop"].toArray();
    QCOMPARE(per_stop.size(), 3);
    QCOMPARE(per_stop[0].toInt(), 78005);
    QCOMPARE(per_stop[1].toInt(), 78378);
    QCOMPARE(per_stop[2].toInt(), 78164);
    QCOMPARE(info["points"].toInt(), 78005 + 78378 + 78164);
    QCOMPARE(info["no_return_per_stop"].toArray()[0].toInt(), 1492);
  }

  void realThreeDtkScansAreInMetresRightHandedZUp() {
    const std::string folder = pvgrid::test::realDataPath("3dtk-nodding-laser");
    if (folder.empty())
      QSKIP("../shared/realdata is not beside the repository");
    const QJsonObject info = infoJson(QString::fromStdString(folder));
    // The robot drives about 1.57 m then 1.81 m forward: 3DTK's z becomes pvgrid's x.
    const QJsonArray poses = info["odometry_poses"].toArray();
    QCOMPARE(poses.size(), 3);
    const QJsonArray p1 = poses[1].toArray();
    const QJsonArray p2 = poses[2].toArray();
    QVERIFY2(std::abs(p1[0].toDouble() - 1.57) < 0.05, "stop 1 is 1.57 m ahead in x");
    QVERIFY2(std::abs(p2[0].toDouble() - p1[0].toDouble() - 1.81) < 0.06, "then 1.81 m more");
    QVERIFY(std::abs(p1[1].toDouble()) < 0.2);
    QVERIFY(std::abs(p1[2].toDouble()) < 0.2);
    // Metres, not centimetres: the points span metres to tens of metres.
    const QJsonObject bounds = info["bounds"].toObject();
    const QJsonArray min = bounds["min"].toArray();
    const QJsonArray max = bounds["max"].toArray();
    for (int axis = 0; axis < 3; ++axis) {
      const double span = max[axis].toDouble() - min[axis].toDouble();
      QVERIFY2(span > 2.0 && span < 80.0, "a span of metres, not centimetres");
    }
    // z up: the scanner stands above the floor, so the lowest points are below it by ~0.5 m or
    // more, and the scene reaches higher above it than below.
    QVERIFY(min[2].toDouble() < -0.3);
  }

  void sampleDatasetReportsItsStopsAndTruth() {
    const QJsonObject info =
        infoJson(QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room")));
    QCOMPARE(info["kind"].toString(), QString("dataset"));
    QVERIFY(info["stops"].toInt() >= 6);
    QCOMPARE(info["points_per_stop"].toArray().size(), info["stops"].toInt());
    qint64 sum = 0;
    for (const auto v : info["points_per_stop"].toArray())
      sum += v.toInt();
    QCOMPARE(static_cast<qint64>(info["points"].toDouble()), sum);
    QCOMPARE(info["lines_per_stop"].toArray()[0].toInt(), 181);
    QVERIFY(info["has_truth"].toBool());
    QVERIFY(info["has_scene"].toBool());
    QCOMPARE(info["sensor"].toObject()["beams"].toInt(), 1081);
  }

  void textOutputNamesKindAndStops() {
    const CliRun run = runPvgrid(
        {"info", QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room"))});
    QCOMPARE(run.exit_code, 0);
    QVERIFY(run.out.contains("dataset"));
    QVERIFY(run.out.contains("stops:"));
  }

  void brokenInputsExitOneWithOneMessage_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");
    QTest::newRow("missing") << "no-such-file.pcd"
                             << "no-such-file.pcd";
    QTest::newRow("binary sweep") << "tests/data/broken/sweep_binary.csv"
                                  << "sweep_binary.csv:4:7: expected text";
    QTest::newRow("missing sweep") << "tests/data/broken/manifest_missing_sweep.json"
                                   << "no_such_stop.csv";
    QTest::newRow("pcd garbage") << "tests/data/broken/garbage.pcd"
                                 << "garbage.pcd";
  }
  void brokenInputsExitOneWithOneMessage() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    const CliRun run =
        runPvgrid({"info", QString::fromStdString(pvgrid::test::sourcePath(file.toStdString()))});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.startsWith("pvgrid: error: "), qPrintable(run.err));
    QVERIFY2(run.err.contains(expected), qPrintable(run.err));
    QCOMPARE(run.err.trimmed().count('\n'), 0);
    QVERIFY(run.out.isEmpty());
  }

  void unknownOptionAndCommandAreErrors() {
    QCOMPARE(runPvgrid({"info", "x", "--jsn"}).exit_code, 1);
    QCOMPARE(runPvgrid({"infos"}).exit_code, 1);
    QCOMPARE(runPvgrid({"info", "--help"}).exit_code, 0);
  }
};

QTEST_GUILESS_MAIN(TestInfoCommand)
#include "TestInfoCommand.moc"
