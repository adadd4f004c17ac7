// pvgrid build --filter (the registration session's JSON keys) and pvgrid eval --report (the
// files of the report), on the first three stops of the sample data.

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "RunPvgrid.h"
#include "TestData.h"
#include "pvgrid/scene/Image.h"

namespace {

/// A dataset of the first `count` stops of sample_data/box-room, written once.
QString sampleSubset(int count) {
  static QString dir;
  if (!dir.isEmpty())
    return dir;
  const QString from = QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room"));
  const QString to =
      QString::fromStdString(pvgrid::test::temporaryDirectory("eval-subset")) + "/box-room-3";
  QDir().mkpath(to);
  QFile manifest(from + "/dataset.json");
  if (!manifest.open(QIODevice::ReadOnly))
    return {};
  QJsonObject root = QJsonDocument::fromJson(manifest.readAll()).object();
  QJsonArray stops = root["stops"].toArray();
  while (stops.size() > count)
    stops.removeLast();
  root["stops"] = stops;
  for (const QJsonValue& stop : stops) {
    const QString sweep = stop.toObject()["sweep"].toString();
    QFile::copy(from + "/" + sweep, to + "/" + sweep);
  }
  QFile::copy(from + "/scene.json", to + "/scene.json");
  QFile out(to + "/dataset.json");
  if (!out.open(QIODevice::WriteOnly))
    return {};
  out.write(QJsonDocument(root).toJson());
  dir = to;
  return dir;
}

QString contents(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return {};
  return QString::fromUtf8(file.readAll());
}

}  // namespace

class TestEvalCommand : public QObject {
  Q_OBJECT
 private slots:
  void buildWithFilterPrintsTheSessionKeysPerStop() {
    const QString input = sampleSubset(3);
    QVERIFY(!input.isEmpty());
    const QString map =
        QString::fromStdString(pvgrid::test::temporaryDirectory("build-filter")) + "/map.pvg";
    const pvgrid::test::CliRun run =
        pvgrid::test::runPvgrid({"build", input, "--out", map, "--filter", "rbf", "--json"});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QVector<QJsonObject> lines = pvgrid::test::jsonLines(run.out);
    QCOMPARE(lines.size(), 4);
    for (int k = 0; k < 3; ++k) {
      const QJsonObject& j = lines[k];
      for (const char* key : {"stop", "points", "occupied", "free", "integrate_ms", "compression",
                              "filter", "pose", "pose_sigma", "match_fitness", "step_ms", "f1",
                              "precision", "recall", "iou", "pose_error_m", "pose_error_deg"}) {
        QVERIFY2(j.contains(key), key);
      }
      QCOMPARE(j["stop"].toInt(), k);
      QCOMPARE(j["filter"].toString(), QString("rbf"));
      QCOMPARE(j["pose"].toArray().size(), 6);
      QCOMPARE(j["pose_sigma"].toArray().size(), 6);
      QVERIFY(j["step_ms"].toDouble() > 0.0);
      QVERIFY(j["f1"].toDouble() > 0.9);
      QVERIFY(j["pose_error_m"].toDouble() < 0.02);
      QVERIFY(j["pose_error_deg"].toDouble() < 0.5);
    }
    QVERIFY(lines[0]["match_fitness"].isNull());  // nothing to match stop 0 against
    QVERIFY(lines[1]["match_fitness"].toDouble() > 0.0);
    // A used match has no reason; a refused one says why (e.g. "not converged within ...").
    for (int k = 0; k < 3; ++k) {
      QVERIFY(lines[k].contains("match_reason"));
      if (lines[k]["match_accepted"].toBool())
        QVERIFY(lines[k]["match_reason"].isNull());
      else if (k > 0)
        QVERIFY(!lines[k]["match_reason"].toString().isEmpty());
    }
    // pose: x, y, z in metres, then roll, pitch, yaw in degrees (stop 1 is at yaw ~3 degrees).
    const QJsonArray pose = lines[1]["pose"].toArray();
    QVERIFY(std::abs(pose[0].toDouble() - 2.1) < 0.05);
    QVERIFY(std::abs(pose[5].toDouble() - 3.0) < 0.5);
    QVERIFY(lines[3]["final"].toBool());
    QVERIFY(QFile::exists(map));
  }

  void evalPrintsTheKeysOfBuildWithFilterPerStop() {
    // The same objects as build --filter, less the per-step blocks and bytes.
    const QString input = sampleSubset(3);
    const QString dir = QString::fromStdString(pvgrid::test::temporaryDirectory("eval-json"));
    const pvgrid::test::CliRun eval = pvgrid::test::runPvgrid(
        {"eval", input, "--filters", "odometry", "--report", dir + "/report", "--json"});
    QVERIFY2(eval.exit_code == 0, qPrintable(eval.err));
    const pvgrid::test::CliRun build = pvgrid::test::runPvgrid(
        {"build", input, "--out", dir + "/map.pvg", "--filter", "odometry", "--json"});
    QVERIFY2(build.exit_code == 0, qPrintable(build.err));
    const QVector<QJsonObject> e = pvgrid::test::jsonLines(eval.out);
    const QVector<QJsonObject> b = pvgrid::test::jsonLines(build.out);
    QCOMPARE(e.size(), 4);
    QCOMPARE(b.size(), 4);
    for (int k = 0; k < 3; ++k) {
      QStringList expected = b[k].keys();
      expected.removeAll("blocks");
      expected.removeAll("bytes");
      QCOMPARE(e[k].keys(), expected);
      for (const char* key : {"stop", "name", "points", "beams", "ray_steps", "occupied"})
        QCOMPARE(e[k][key], b[k][key]);
    }
  }

  void evalWritesAnHtmlReportWithPlotsAndAMarkdownTwin() {
    const QString input = sampleSubset(3);
    const QString dir =
        QString::fromStdString(pvgrid::test::temporaryDirectory("eval-report")) + "/report";
    const pvgrid::test::CliRun run =
        pvgrid::test::runPvgrid({"eval", input, "--filters", "rbf,brf", "--report", dir});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QString html = contents(dir + "/index.html");
    const QString md = contents(dir + "/report.md");
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    for (const char* png : {"pose_error.png", "accuracy.png", "runtime.png", "runtime_parts.png",
                            "compression.png"}) {
      QVERIFY2(html.contains(QString("<img src=\"%1\"").arg(png)), png);
      QVERIFY2(md.contains(QString("](%1)").arg(png)), png);
      const pvgrid::RgbImage image = pvgrid::readPng((dir + "/" + png).toStdString());
      QCOMPARE(image.width, 720);
      QCOMPARE(image.height, 420);
      // Not blank: lines and text in more than one colour.
      int coloured = 0;
      for (std::size_t i = 0; i + 2 < image.pixels.size(); i += 3) {
        if (image.pixels[i] != image.pixels[i + 1] || image.pixels[i + 1] != image.pixels[i + 2])
          ++coloured;
      }
      QVERIFY2(coloured > 100, png);
    }
    QVERIFY(md.contains("| figure | thesis | rbf | brf |"));
    QVERIFY(md.contains("| accuracy (F1 of the final map) | 0.87 |"));
    QVERIFY(md.contains("| runtime per registration after the fifth (s) | 0.23 |"));
    QVERIFY(md.contains("| compression (decades) | 2 |"));
    QVERIFY(md.contains("## Options"));
    QVERIFY(html.contains("<td>0.87</td>"));
  }

  void aReportThatCannotBeWrittenLeavesTheEarlierOneAsItWas() {
    const QString dir =
        QString::fromStdString(pvgrid::test::temporaryDirectory("eval-blocked")) + "/report";
    QVERIFY(QDir().mkpath(dir + "/report.md"));  // a folder where the Markdown file goes
    QFile old_plot(dir + "/runtime.png");
    QVERIFY(old_plot.open(QIODevice::WriteOnly));
    old_plot.write("an earlier plot");
    old_plot.close();
    const pvgrid::test::CliRun run = pvgrid::test::runPvgrid(
        {"eval", sampleSubset(2), "--resolution", "0.2", "--filters", "odometry", "--report", dir});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("report.md") && run.err.contains("nothing was written"),
             qPrintable(run.err));
    QCOMPARE(contents(dir + "/runtime.png"), QString("an earlier plot"));
    QVERIFY(!QFile::exists(dir + "/index.html"));
  }

  void filterModelOptionsReachTheFusionAndTheReport() {
    const QString input = sampleSubset(3);
    const QString map =
        QString::fromStdString(pvgrid::test::temporaryDirectory("build-filter-options")) +
        "/map.pvg";
    // Stop 1's y sigma: the prior's is about 4.7 mm (epsilon 0.05 of a 9.4 cm motion).
    const auto stopOneSigmaY = [&](const QStringList& extra) {
      QStringList args = {"build", input, "--out", map, "--filter", "rbf", "--json"};
      args << extra;
      const pvgrid::test::CliRun run = pvgrid::test::runPvgrid(args);
      if (run.exit_code != 0)
        return -1.0;
      return pvgrid::test::jsonLines(run.out)[1]["pose_sigma"].toArray()[1].toDouble();
    };
    // A measurement floor of 1 m leaves the prior as it is; a floor of 0.5 mm makes the match
    // decide (its own sigma is a fraction of a millimetre here).
    const double prior_only = stopOneSigmaY({"--measurement-floor", "1,30"});
    const double match = stopOneSigmaY({"--measurement-floor", "0.0005,0.01"});
    QVERIFY2(prior_only > 0.004 && prior_only < 0.006, qPrintable(QString::number(prior_only)));
    QVERIFY2(match > 0.0 && match < 0.001, qPrintable(QString::number(match)));
    // A wider odometry floor widens the prior (and so the posterior without a match); with
    // epsilon 0.01 the floor alone decides.
    const double wide = stopOneSigmaY({"--measurement-floor", "1,30", "--odometry-epsilon", "0.01",
                                       "--odometry-floor", "0.02,1"});
    QVERIFY2(wide > 0.019, qPrintable(QString::number(wide)));
    const double narrow = stopOneSigmaY({"--measurement-floor", "1,30", "--odometry-epsilon",
                                         "0.01", "--odometry-floor", "0.001,1"});
    QVERIFY2(narrow < 0.005, qPrintable(QString::number(narrow)));

    const QString dir =
        QString::fromStdString(pvgrid::test::temporaryDirectory("eval-options")) + "/report";
    const pvgrid::test::CliRun eval =
        pvgrid::test::runPvgrid({"eval", input, "--filters", "rbf", "--report", dir,
                                 "--match-max-range", "7.5", "--odometry-floor", "0.002,0.1"});
    QVERIFY2(eval.exit_code == 0, qPrintable(eval.err));
    const QString md = contents(dir + "/report.md");
    QVERIFY2(md.contains("hits within 7.5 m"), qPrintable(md));
    QVERIFY2(md.contains("odometry floors 0.002 m / 0.1 deg"), qPrintable(md));

    for (const QStringList& bad : QList<QStringList>{
             {"--measurement-floor", "0.001"},
             {"--measurement-floor", "-1,2"},
             {"--odometry-epsilon", "x"},
             {"--match-max-range", "-3"},
         }) {
      QStringList args = {"build", input, "--out", map, "--filter", "rbf"};
      args << bad;
      const pvgrid::test::CliRun run = pvgrid::test::runPvgrid(args);
      QVERIFY2(run.exit_code == 1, qPrintable(bad.join(' ')));
      QCOMPARE(run.err.count('\n'), 1);
      QVERIFY2(run.err.startsWith("pvgrid: error: --"), qPrintable(run.err));
    }
    // Without --filter there is no session to apply them to.
    const pvgrid::test::CliRun ignored =
        pvgrid::test::runPvgrid({"build", input, "--out", map, "--odometry-epsilon", "0.1"});
    QCOMPARE(ignored.exit_code, 1);
    QVERIFY2(ignored.err.contains("--odometry-epsilon applies only with --filter"),
             qPrintable(ignored.err));
    // render --filter takes the same options.
    const QString png =
        QString::fromStdString(pvgrid::test::temporaryDirectory("render-options")) + "/r.png";
    const pvgrid::test::CliRun render_ignored =
        pvgrid::test::runPvgrid({"render", input, "--out", png, "--match-max-range", "5"});
    QCOMPARE(render_ignored.exit_code, 1);
    QVERIFY2(render_ignored.err.contains("--match-max-range applies only with --filter"),
             qPrintable(render_ignored.err));
    const pvgrid::test::CliRun render_bad = pvgrid::test::runPvgrid(
        {"render", input, "--out", png, "--filter", "rbf", "--odometry-floor", "1"});
    QCOMPARE(render_bad.exit_code, 1);
    QVERIFY2(render_bad.err.contains("--odometry-floor"), qPrintable(render_bad.err));
    QVERIFY(!QFile::exists(png));
  }

  void renderStepsShareOneHeightScale() {
    // Stop 0 and stop 1 span other heights; with --steps both pictures' clouds use the z range
    // of every stop, so the scalar bars (colours and labels) of the cloud views are the same.
    const QString dir =
        QString::fromStdString(pvgrid::test::temporaryDirectory("render-steps-scale")) + "/steps";
    const pvgrid::test::CliRun run =
        pvgrid::test::runPvgrid({"render", sampleSubset(3), "--steps", "--side-by-side", "--stop",
                                 "1", "--resolution", "0.2", "--size", "800x300", "--out", dir});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const pvgrid::RgbImage a = pvgrid::readPng((dir + "/step_000.png").toStdString());
    const pvgrid::RgbImage b = pvgrid::readPng((dir + "/step_001.png").toStdString());
    QCOMPARE(a.width, 800);
    QCOMPARE(b.width, 800);
    // The cloud view is the left half; its scalar bar and labels lie in its right fifth.
    int differing = 0;
    int coloured = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = 320; x < 400; ++x) {
        const std::uint8_t* p = a.at(x, y);
        const std::uint8_t* q = b.at(x, y);
        if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
          ++differing;
        if (p[0] != p[1] || p[1] != p[2])
          ++coloured;
      }
    }
    QVERIFY2(coloured > 200, qPrintable(QString::number(coloured)));  // the bar is there
    QCOMPARE(differing, 0);
  }

  void evalRefusesItsMistakesBeforeRegistering() {
    const QString file =
        QString::fromStdString(pvgrid::test::temporaryDirectory("eval-refusals")) + "/a-file";
    {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly));
    }
    const pvgrid::test::CliRun onto_file =
        pvgrid::test::runPvgrid({"eval", sampleSubset(3), "--report", file});
    QCOMPARE(onto_file.exit_code, 1);
    QVERIFY2(onto_file.err.contains("a folder of outputs is needed here"),
             qPrintable(onto_file.err));
    QVERIFY(onto_file.out.isEmpty());  // no filter ran
    // "FILE/" and "FILE/report" are refused as early (a trailing slash used to slip through).
    for (const QString& report : {file + "/", file + "/report"}) {
      const pvgrid::test::CliRun below =
          pvgrid::test::runPvgrid({"eval", sampleSubset(3), "--report", report});
      QCOMPARE(below.exit_code, 1);
      QVERIFY2(below.err.contains("is a file") && below.out.isEmpty(), qPrintable(below.err));
    }
    const pvgrid::test::CliRun twice = pvgrid::test::runPvgrid(
        {"eval", sampleSubset(3), "--filters", "rbf,rbf", "--report", "/tmp/unused"});
    QCOMPARE(twice.exit_code, 1);
    QVERIFY2(twice.err.contains("--filters names 'rbf' twice"), qPrintable(twice.err));
  }

  void evalRejectsAnUnknownFilter() {
    const pvgrid::test::CliRun run = pvgrid::test::runPvgrid(
        {"eval", sampleSubset(3), "--filters", "rbf,kalman", "--report", "/tmp/unused"});
    QVERIFY(run.exit_code != 0);
    QVERIFY2(run.err.contains("unknown pose filter 'kalman'"), qPrintable(run.err));
  }
};

QTEST_APPLESS_MAIN(TestEvalCommand)
#include "TestEvalCommand.moc"
