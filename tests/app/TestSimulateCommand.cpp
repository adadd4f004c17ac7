#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include "RunPvgrid.h"
#include "TestData.h"

namespace {

/// The seed sample_data/README.md documents for sample_data/box-room.
constexpr const char* kSampleSeed = "2026";

using Run = pvgrid::test::CliRun;
using pvgrid::test::runPvgrid;

QString source(const char* relative) {
  return QString::fromStdString(pvgrid::test::sourcePath(relative));
}

QByteArray contents(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return {};
  return file.readAll();
}

}  // namespace

class TestSimulateCommand : public QObject {
  Q_OBJECT
 private slots:
  void reproducesSampleDataBitForBit() {
    const QString out =
        QString::fromStdString(pvgrid::test::temporaryDirectory("simulate")) + "/box-room";
    const Run run = runPvgrid({"simulate", "--scene", source("sample_data/scene.json"), "--out",
                               out, "--seed", kSampleSeed});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QCOMPARE(run.out.count('\n'), 1);
    QVERIFY(run.out.contains(" stops, "));

    const QDir expected(source("sample_data/box-room"));
    const QStringList files = expected.entryList(QDir::Files, QDir::Name);
    QVERIFY(files.contains("dataset.json"));
    QVERIFY(files.contains("scene.json"));
    QVERIFY(files.contains("stop_00.csv"));
    QCOMPARE(QDir(out).entryList(QDir::Files, QDir::Name), files);
    for (const QString& file : files) {
      const QByteArray want = contents(expected.filePath(file));
      QVERIFY2(!want.isEmpty(), qPrintable(file));
      QVERIFY2(contents(out + "/" + file) == want, qPrintable(file + " differs"));
    }
  }
  void jsonSummaryCountsWhatWasWritten() {
    const QString out =
        QString::fromStdString(pvgrid::test::temporaryDirectory("simulate-json")) + "/data";
    const Run run = runPvgrid({"simulate", "--scene", source("sample_data/scene.json"), "--out",
                               out, "--seed", "5", "--json"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QJsonObject j = QJsonDocument::fromJson(run.out.toUtf8()).object();
    QCOMPARE(j.value("seed").toInt(), 5);
    QCOMPARE(j.value("stops").toInt(), 8);
    QCOMPARE(j.value("lines").toInt(), 8 * 181);
    QCOMPARE(j.value("beams").toInt(), 1081);
    // The room is closed: only dropout (0.2 %) leaves beams without a return.
    const double beams = 8.0 * 181 * 1081;
    QVERIFY(j.value("points").toDouble() > 0.99 * beams);
    QVERIFY(j.value("no_return").toDouble() < 0.004 * beams);
    qint64 bytes = 0;
    for (const QFileInfo& info : QDir(out).entryInfoList(QDir::Files))
      bytes += info.size();
    QCOMPARE(static_cast<qint64>(j.value("bytes").toDouble()), bytes);
  }
  void brokenSceneFileFailsWithOneLineNamingIt() {
    const QString dir = QString::fromStdString(pvgrid::test::temporaryDirectory("simulate-bad"));
    const QString scene = dir + "/broken-scene.json";
    QFile file(scene);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\n  \"boxes\": [ {\"center\": [1, 2, \n");
    file.close();
    for (const QString& path : {scene, dir + "/missing-scene.json"}) {
      const Run run = runPvgrid({"simulate", "--scene", path, "--out", dir + "/out"});
      QCOMPARE(run.exit_status, QProcess::NormalExit);
      QCOMPARE(run.exit_code, 1);
      QCOMPARE(run.err.count('\n'), 1);
      QVERIFY2(run.err.contains(path), qPrintable(run.err));
      QVERIFY(run.out.isEmpty());
      QVERIFY(!QFile::exists(dir + "/out/dataset.json"));
    }
  }
  void missingOptionsAreErrors() {
    const Run run = runPvgrid({"simulate", "--out", "somewhere"});
    QCOMPARE(run.exit_code, 1);
    QVERIFY(run.err.contains("--scene"));
    const Run negative = runPvgrid(
        {"simulate", "--scene", source("sample_data/scene.json"), "--out", "x", "--seed", "-3"});
    QCOMPARE(negative.exit_code, 1);
    QVERIFY(negative.err.contains("--seed"));
  }
  void helpDocumentsTheOptionsAndTheSeedDefault() {
    const Run run = runPvgrid({"simulate", "--help"});
    QCOMPARE(run.exit_code, 0);
    for (const char* word : {"--scene", "--out", "--seed", "--json", "(default 1)"}) {
      QVERIFY2(run.out.contains(word), word);
    }
  }
};

QTEST_APPLESS_MAIN(TestSimulateCommand)
#include "TestSimulateCommand.moc"
