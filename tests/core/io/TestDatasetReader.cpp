#include <QtTest>

#include <filesystem>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/io/PointCloudFile.h"

using namespace pvgrid;
using pvgrid::test::errorOf;

namespace {

/// Records the reports and cancels after `cancel_after` of them (never when negative).
class RecordingProgress : public Progress {
 public:
  explicit RecordingProgress(int cancel_after = -1) : cancel_after_(cancel_after) {}
  void update(double fraction, std::string_view stage) override {
    fractions.push_back(fraction);
    stages.emplace_back(stage);
  }
  bool isCancelled() const override {
    return cancel_after_ >= 0 && static_cast<int>(fractions.size()) >= cancel_after_;
  }
  std::vector<double> fractions;
  std::vector<std::string> stages;

 private:
  int cancel_after_;
};

std::string writeSmallDataset(const std::string& name) {
  const std::string folder = test::temporaryDirectory(name);
  test::writeText(folder + "/a.csv", "# pvgrid-sweep 1\ntime,tilt,r0,r1\n0,0,1,2\n");
  test::writeText(
      folder + "/dataset.json",
      R"({"format": "pvgrid-dataset", "version": 1, "name": "small", "sensor": {"beams": 2},
                      "stops": [{"sweep": "a.csv", "odometry": [0, 0, 0, 0, 0, 0]},
                                {"sweep": "a.csv", "odometry": [1, 0, 0, 0, 0, 0]}]})");
  return folder;
}

}  // namespace

class TestDatasetReader : public QObject {
  Q_OBJECT
 private slots:
  void inputKindsAreDetected() {
    const std::string folder = writeSmallDataset("reader-kinds");
    QCOMPARE(detectInputKind(folder), DatasetKind::Manifest);
    QCOMPARE(detectInputKind(folder + "/dataset.json"), DatasetKind::Manifest);
    QCOMPARE(detectInputKind(folder + "/a.csv"), DatasetKind::Sweep);
    test::writeText(folder + "/points.csv", "x,y,z\n1,2,3\n");
    QCOMPARE(detectInputKind(folder + "/points.csv"), DatasetKind::Cloud);
    if (!test::realDataPath("3dtk-nodding-laser").empty()) {
      QCOMPARE(detectInputKind(test::realDataPath("3dtk-nodding-laser")), DatasetKind::ThreeDtk);
    }
  }
  void unsupportedInputsAreClearErrors() {
    const std::string folder = test::temporaryDirectory("reader-unsupported");
    test::writeText(folder + "/notes.doc", "hello");
    const std::string message = errorOf([&] { detectInputKind(folder + "/notes.doc"); });
    QVERIFY2(message.find("notes.doc") != std::string::npos, message.c_str());
    QVERIFY2(message.find("not a pvgrid input") != std::string::npos, message.c_str());
    QVERIFY2(message.find("a dataset folder, dataset.json, a 3DTK scan folder, a sweep CSV or a "
                          "PCD/PLY/XYZ cloud") != std::string::npos,
             message.c_str());
    QVERIFY_EXCEPTION_THROWN(detectInputKind(folder + "/missing.csv"), FileError);
    QVERIFY_EXCEPTION_THROWN(detectInputKind(folder), ParseError);  // a folder of nothing known
  }
  void loadsEachKind() {
    const std::string folder = writeSmallDataset("reader-load");
    const Dataset manifest = loadDataset(folder);
    QCOMPARE(manifest.kind, DatasetKind::Manifest);
    QCOMPARE(manifest.name, std::string("small"));
    QCOMPARE(manifest.stops.size(), std::size_t(2));
    QCOMPARE(manifest.source, folder);

    const Dataset sweep = loadDataset(folder + "/a.csv");
    QCOMPARE(sweep.kind, DatasetKind::Sweep);
    QCOMPARE(sweep.stops.size(), std::size_t(1));
    QCOMPARE(sweep.sensor.beams, 2);
    QVERIFY(sweep.stops[0].hasSweep());
    QCOMPARE(sweep.name, std::string("a"));

    Cloud cloud;
    cloud.add(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f::Zero(), BeamKind::Hit);
    writePointCloud(folder + "/one.pcd", cloud);
    const Dataset single = loadDataset(folder + "/one.pcd");
    QCOMPARE(single.kind, DatasetKind::Cloud);
    QCOMPARE(std::get<Cloud>(single.stops[0].data).points[0], Eigen::Vector3f(1, 2, 3));
  }
  void loadsTheRealThreeDtkFolder() {
    const std::string folder = test::realDataPath("3dtk-nodding-laser");
    if (folder.empty())
      QSKIP("no ../shared/realdata");
    RecordingProgress progress;
    const Dataset d = loadDataset(folder, progress);
    QCOMPARE(d.kind, DatasetKind::ThreeDtk);
    QCOMPARE(d.name, std::string("3dtk-nodding-laser"));
    QCOMPARE(d.stops.size(), std::size_t(3));
    QVERIFY(progress.stages.size() >= 3);
    QCOMPARE(progress.stages[1], std::string("reading scan001.3d"));
    QCOMPARE(progress.fractions.back(), 1.0);
  }
  void progressReportsPerStopAndCancels() {
    const std::string folder = writeSmallDataset("reader-progress");
    RecordingProgress progress;
    loadDataset(folder, progress);
    QCOMPARE(progress.stages.front(), std::string("reading sweep 1 of 2"));
    QCOMPARE(progress.fractions[1], 0.5);
    RecordingProgress cancelling(1);
    QVERIFY_EXCEPTION_THROWN(loadDataset(folder, cancelling), Cancelled);
  }
};

PVGRID_IO_SUITE(TestDatasetReader);
#include "TestDatasetReader.moc"
