#include <QtTest>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

#include "RunPvgrid.h"
#include "TestData.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/VoxelGrid.h"

namespace {

using Run = pvgrid::test::CliRun;
using pvgrid::test::runPvgrid;

QString source(const char* relative) {
  return QString::fromStdString(pvgrid::test::sourcePath(relative));
}

QString temporary(const char* name) {
  return QString::fromStdString(pvgrid::test::temporaryDirectory(name));
}

using pvgrid::test::jsonLines;

/// Occupied cell counts after each stop of the sample dataset, integrated here directly.
std::vector<std::size_t> occupiedPerStop(double resolution, pvgrid::CellCounts& last) {
  const pvgrid::Dataset d = pvgrid::loadDataset(pvgrid::test::sourcePath("sample_data/box-room"));
  pvgrid::OccupancyOptions o;
  o.resolution = resolution;
  pvgrid::VoxelGrid grid(o);
  std::vector<std::size_t> occupied;
  for (std::size_t k = 0; k < d.stops.size(); ++k) {
    grid.integrate(d.stopCloud(k).transformed(d.odometryPose(k)), static_cast<int>(k));
    occupied.push_back(grid.counts().occupied);
  }
  last = grid.counts();
  return occupied;
}

}  // namespace

class TestBuildCommand : public QObject {
  Q_OBJECT
 private slots:
  void buildPrintsOneObjectPerStopAndMatchesTheGrid() {
    const QString map = temporary("build-json") + "/box-room.pvg";
    const Run run = runPvgrid(
        {"build", source("sample_data/box-room"), "--out", map, "--resolution", "0.1", "--json"});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QVector<QJsonObject> lines = jsonLines(run.out);
    pvgrid::CellCounts last;
    const std::vector<std::size_t> expected = occupiedPerStop(0.1, last);
    QCOMPARE(lines.size(), int(expected.size()) + 1);
    double previous_points = 0;
    for (int k = 0; k < int(expected.size()); ++k) {
      const QJsonObject& j = lines[k];
      for (const char* key : {"stop", "points", "occupied", "free", "integrate_ms", "compression",
                              "ray_steps", "blocks", "bytes"}) {
        QVERIFY2(j.contains(key), key);
      }
      QCOMPARE(j["stop"].toInt(), k);
      QCOMPARE(std::size_t(j["occupied"].toDouble()), expected[k]);
      QVERIFY(j["points"].toDouble() > 0);
      QVERIFY(j["compression"].isDouble());
      previous_points += j["points"].toDouble();
      QVERIFY(std::abs(j["compression"].toDouble() -
                       std::log10(previous_points / j["occupied"].toDouble())) < 1e-9);
    }
    const QJsonObject& final = lines.back();
    QVERIFY(final["final"].toBool());
    QCOMPARE(std::size_t(final["occupied"].toDouble()), last.occupied);
    QCOMPARE(std::size_t(final["free"].toDouble()), last.free);
    QCOMPARE(final["resolution"].toDouble(), 0.1);
    QCOMPARE(final["out"].toString(), map);
    QVERIFY(final["bytes"].toDouble() > 0);

    const pvgrid::VoxelGrid loaded = pvgrid::loadMap(map.toStdString());
    QCOMPARE(loaded.counts().occupied, last.occupied);
    QCOMPARE(loaded.counts().free, last.free);
    QCOMPARE(loaded.sweepCount(), int(expected.size()));

    const Run info = runPvgrid({"info", map, "--json"});
    QVERIFY2(info.exit_code == 0, qPrintable(info.err));
    const QJsonObject j = QJsonDocument::fromJson(info.out.toUtf8()).object();
    QCOMPARE(j["kind"].toString(), QString("map"));
    QCOMPARE(j["format"].toString(), QString("pvg"));
    QCOMPARE(j["resolution"].toDouble(), 0.1);
    QCOMPARE(std::size_t(j["occupied"].toDouble()), last.occupied);
    QCOMPARE(std::size_t(j["free"].toDouble()), last.free);
    QCOMPARE(std::size_t(j["bytes"].toDouble()), loaded.memoryBytes());
    QCOMPARE(j["file_bytes"].toDouble(), double(QFile(map).size()));
    QCOMPARE(j["sweeps"].toInt(), int(expected.size()));
    QVERIFY(j["bounds"].isObject());
    QVERIFY(j["options"].isObject());
    QVERIFY(j["options_stored"].toBool());
    QCOMPARE(j["options"].toObject()["mode"].toString(), QString("crisp"));
  }
  void buildWritesOctomapFilesByExtension() {
    const QString map = temporary("build-bt") + "/corner.bt";
    const Run run = runPvgrid({"build", source("tests/data/render/room-corner.xyz"), "--out", map,
                               "--resolution", "0.1", "--origin", "0.5,0.5,0.5"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY(run.out.contains("wrote"));
    QCOMPARE(run.err, QString());  // liboctomap's writer prints " done." to stderr; pvgrid not
    const Run info = runPvgrid({"info", map, "--json"});
    QVERIFY2(info.exit_code == 0, qPrintable(info.err));
    const QJsonObject j = QJsonDocument::fromJson(info.out.toUtf8()).object();
    QCOMPARE(j["format"].toString(), QString("bt"));
    QVERIFY(j["occupied"].toDouble() > 0);
    // A .bt keeps no options: info says so instead of naming a mode.
    QVERIFY(!j["options_stored"].toBool());
    QVERIFY(j["options"].toObject()["mode"].isNull());
    const Run text = runPvgrid({"info", map});
    QVERIFY(text.out.contains("not stored in OctoMap files"));
  }
  void benchPrintsEveryRequiredKey() {
    const Run run = runPvgrid({"bench", "--against", "octomap", "--resolution", "0.1,0.2",
                               source("tests/data/render/room-corner.xyz"), "--threads", "1,2",
                               "--runs", "1", "--json"});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY(!run.out.contains("nan"));
    QVERIFY(!run.out.contains("inf"));
    const QVector<QJsonObject> lines = jsonLines(run.out);
    QCOMPARE(lines.size(), 4);
    for (const QJsonObject& j : lines) {
      for (const char* key :
           {"resolution", "points", "pvgrid_ms", "octomap_ms", "speedup", "ray_steps_per_s",
            "pvgrid_occupied", "octomap_occupied", "pvgrid_free", "octomap_free", "agreement",
            "pvgrid_bytes", "octomap_bytes", "threads", "ray_steps", "pvgrid_cpu_ms",
            "octomap_cpu_ms", "core_scaling", "input"}) {
        QVERIFY2(j.contains(key), key);
      }
      QCOMPARE(j["agreement"].toDouble(), 1.0);
      QCOMPARE(j["pvgrid_occupied"].toDouble(), j["octomap_occupied"].toDouble());
      QCOMPARE(j["pvgrid_free"].toDouble(), j["octomap_free"].toDouble());
    }
    QCOMPARE(lines[0]["resolution"].toDouble(), 0.1);
    QCOMPARE(lines[1]["threads"].toInt(), 2);
    QCOMPARE(lines[2]["resolution"].toDouble(), 0.2);
  }
  void benchAgreesWithOctomapOnASweepWithMovingOrigins() {
    // A tilting sweep's beams each have their own optical centre: OctoMap gets them one by one.
    const Run run =
        runPvgrid({"bench", "--against", "octomap", "--resolution", "0.2",
                   source("sample_data/box-room/stop_00.csv"), "--runs", "1", "--json"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QVector<QJsonObject> lines = jsonLines(run.out);
    QCOMPARE(lines.size(), 1);
    QCOMPARE(lines[0]["agreement"].toDouble(), 1.0);
    QCOMPARE(lines[0]["same_log_odds"].toDouble(), lines[0]["union_cells"].toDouble());
    QVERIFY(lines[0]["pvgrid_occupied"].toDouble() > 100);
  }
  void brokenInputsExitWithOneMessage() {
    const QString dir = temporary("build-broken");
    const QString cloud = source("tests/data/render/room-corner.xyz");
    const QList<QStringList> cases = {
        {"build", dir + "/missing", "--out", dir + "/m.pvg"},
        {"build", cloud, "--out", dir + "/m.txt"},
        {"build", cloud},
        {"build", cloud, "--out", dir + "/m.pvg", "--resolution", "5"},
        {"build", cloud, "--out", dir + "/m.pvg", "--mode", "fuzzy"},
        {"build", cloud, "--out", dir + "/no/such/dir/m.pvg"},
        {"build", source("sample_data/box-room"), "--out", dir + "/m.pvg", "--origin", "1,2,3"},
        {"bench", cloud, "--against", "bonxai", "--resolution", "0.1"},
        {"bench", cloud, "--against", "octomap"},
        // Refused before any work (OctoMap itself crashed on a negative resolution).
        {"bench", cloud, "--against", "octomap", "--resolution", "-0.2", "--runs", "1"},
        {"bench", cloud, "--against", "octomap", "--resolution", "0", "--runs", "1"},
        {"bench", cloud, "--against", "octomap", "--resolution", "0.2,", "--runs", "1"},
        {"info", dir + "/missing.pvg"},
        // Options typed twice, or not as plain decimal, never pass silently.
        {"build", cloud, "--out", dir + "/a.pvg", "--out", dir + "/b.pvg"},
        {"build", cloud, "--out", dir + "/m.pvg", "--resolution", "0x0.1p0"},
        {"build", cloud, "--out", dir + "/m.pvg", "--threads", "1.0"},
        {"build", cloud, "--out", dir + "/m.pvg", "--threads", "0x1"},
        {"build", cloud, "--out", dir + "/m.pvg", "--origin", "1,2,3,"},
        {"build", "--out", dir + "/m.pvg"},
        // An output that is a folder is refused before the integration.
        {"build", cloud, "--out", dir},
    };
    for (const QStringList& args : cases) {
      const Run run = runPvgrid(args);
      QCOMPARE(run.exit_status, QProcess::NormalExit);
      QVERIFY2(run.exit_code == 1, qPrintable(args.join(' ') + ": " + run.err));
      QCOMPARE(run.err.count('\n'), 1);
      QVERIFY2(run.err.startsWith("pvgrid: error: "), qPrintable(run.err));
      QVERIFY(run.out.isEmpty());
    }
    const Run twice = runPvgrid({"build", cloud, "--out", dir + "/a.pvg", "--out", dir + "/b.pvg"});
    QCOMPARE(twice.err, QString("pvgrid: error: option '--out' is given twice ('" + dir +
                                "/a.pvg', '" + dir + "/b.pvg'); give it once\n"));
    const Run flag_twice = runPvgrid({"info", cloud, "--json", "--json"});
    QCOMPARE(flag_twice.err,
             QString("pvgrid: error: option '--json' is given twice; give it once\n"));
    // An option where a value belongs: the value is missing (no file named "--json").
    const Run swallowed = runPvgrid({"build", cloud, "--out", "--json"});
    QCOMPARE(swallowed.err, QString("pvgrid: error: option '--out' needs a value MAP, found "
                                    "the option '--json' (--out=--json gives it that value)\n"));
    QVERIFY(!QFileInfo::exists("--json"));
    // bench's whole numbers: exact, in range before they are narrowed.
    const struct {
      QStringList args;
      QString message;
    } bench_cases[] = {
        {{"--runs", "4294967298"}, "--runs: expected 1 to 100000, found '4294967298'"},
        {{"--octomap-runs", "-1"}, "--octomap-runs: expected 0 to 100000, found '-1'"},
        {{"--threads", "1.0"}, "--threads: expected a whole number, found '1.0'"},
        {{"--threads", "1,0"}, "--threads: expected whole numbers 1 to 256, found '0'"},
    };
    for (const auto& c : bench_cases) {
      const Run run = runPvgrid(
          QStringList{"bench", cloud, "--against", "octomap", "--resolution", "0.2"} + c.args);
      QCOMPARE(run.exit_code, 1);
      QCOMPARE(run.err, "pvgrid: error: " + c.message + "\n");
    }
    const Run none = runPvgrid({"register", cloud});
    QCOMPARE(none.err, QString("pvgrid: error: pvgrid register takes SOURCE TARGET, found '" +
                               cloud + "' (see pvgrid register --help)\n"));
  }
};

QTEST_APPLESS_MAIN(TestBuildCommand)
#include "TestBuildCommand.moc"
