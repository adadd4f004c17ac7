#include <QtTest>

#include <cmath>
#include <filesystem>
#include <map>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetManifest.h"

using namespace pvgrid;
using pvgrid::test::errorOf;

namespace {

Sweep smallSweep(const SensorModel& sensor, int seed) {
  Sweep sweep;
  sweep.t_final = 0.05;
  sweep.phi_start = -0.5;
  sweep.phi_end = 0.5;
  for (int i = 0; i < 3; ++i) {
    SweepLine line;
    line.time = 0.025 * i;
    if (i != 1)
      line.tilt = -0.5 + 0.5 * i;
    for (int j = 0; j < sensor.beams; ++j) {
      line.ranges.push_back(j % 50 == 0 ? 0.0f
                                        : static_cast<float>((1000 + 7 * j + seed) / 1000.0));
    }
    sweep.lines.push_back(line);
  }
  return sweep;
}

Dataset makeDataset() {
  Dataset dataset;
  dataset.name = "three stops";
  dataset.sensor = SensorModel::sickLms();
  dataset.sensor.optical_offset = Eigen::Vector3d(0.01, 0.0, 0.05);
  dataset.sensor.mount = Pose::fromXyzRpy(0.2, 0.0, 0.4, 0.0, degToRad(2.0), 0.0);
  Scene scene;
  Aabb room;
  room.extend(Eigen::Vector3d(-5, -4, 0));
  room.extend(Eigen::Vector3d(5, 4, 3));
  scene.room = room;
  scene.boxes.push_back({Eigen::Vector3d(1, 2, 0.5), Eigen::Vector3d(1, 1, 1), degToRad(30.0)});
  for (int k = 0; k < 3; ++k) {
    Stop stop;
    stop.name = "stop " + std::to_string(k);
    Sweep sweep = smallSweep(dataset.sensor, k);
    if (k == 2) {
      sweep.pose_initial = Pose::fromXyzRpy(0, 0, 0, 0, 0, 0);
      sweep.pose_final = Pose::fromXyzRpy(0.1, 0, 0, 0, 0, degToRad(5.0));
    }
    stop.data = sweep;
    stop.odometry =
        Pose::fromXyzRpy(k == 0 ? 0.0 : 1.0, 0.1 * k, 0.0, 0.01, -0.02, degToRad(10.0 * k));
    stop.truth = Pose::fromXyzRpy(1.02 * k, 0.1 * k, 0.0, 0.0, 0.0, degToRad(10.0 * k));
    if (k == 1)
      stop.reference = Pose::fromXyzRpy(1.0, 0.1, 0.0, 0, 0, degToRad(10.0));
    scene.stops.push_back(*stop.truth);
    dataset.stops.push_back(stop);
  }
  dataset.scene = scene;
  return dataset;
}

bool samePose(const Pose& a, const Pose& b) {
  return a.translationDistance(b) < 1e-12 && a.rotationDistance(b) < 1e-12;
}

}  // namespace

class TestDatasetManifest : public QObject {
  Q_OBJECT
 private slots:
  void writtenDatasetReadsBackIdentically() {
    const std::string folder = test::temporaryDirectory("manifest-roundtrip") + "/data";
    const Dataset written = makeDataset();
    writeDataset(folder, written);
    QVERIFY(std::filesystem::exists(folder + "/stop_02.csv"));
    QVERIFY(std::filesystem::exists(folder + "/scene.json"));
    const Dataset read = readDatasetManifest(folder);
    QCOMPARE(read.kind, DatasetKind::Manifest);
    QCOMPARE(read.name, written.name);
    QCOMPARE(read.sensor.name, written.sensor.name);
    QCOMPARE(read.sensor.beams, written.sensor.beams);
    QCOMPARE(read.sensor.angle_min, written.sensor.angle_min);
    QCOMPARE(read.sensor.range_max, written.sensor.range_max);
    QCOMPARE(read.sensor.beam_time_increment, written.sensor.beam_time_increment);
    QCOMPARE(read.sensor.sigma_far, written.sensor.sigma_far);
    QCOMPARE(read.sensor.optical_offset, written.sensor.optical_offset);
    QVERIFY(samePose(read.sensor.mount, written.sensor.mount));
    QCOMPARE(read.stops.size(), std::size_t(3));
    for (std::size_t k = 0; k < 3; ++k) {
      const Stop& a = written.stops[k];
      const Stop& b = read.stops[k];
      QCOMPARE(b.name, a.name);
      QVERIFY(b.source.find("stop_0" + std::to_string(k) + ".csv") != std::string::npos);
      QVERIFY(samePose(b.odometry, a.odometry));
      QVERIFY(b.truth && samePose(*b.truth, *a.truth));
      QCOMPARE(b.reference.has_value(), a.reference.has_value());
      const Sweep& sa = std::get<Sweep>(a.data);
      const Sweep& sb = std::get<Sweep>(b.data);
      QCOMPARE(sb.pose_initial.has_value(), sa.pose_initial.has_value());
      if (sa.pose_final)
        QVERIFY(samePose(*sb.pose_final, *sa.pose_final));
      QCOMPARE(sb.lines.size(), sa.lines.size());
      QCOMPARE(sb.lines[1].hasTilt(), false);
      QCOMPARE(sb.lines[2].ranges, sa.lines[2].ranges);
    }
    QVERIFY(samePose(*read.stops[1].reference, *written.stops[1].reference));
    QVERIFY(read.scene.has_value());
    QCOMPARE(read.scene->boxes.size(), std::size_t(1));
    QCOMPARE(read.scene->room->max, Eigen::Vector3d(5, 4, 3));
    QVERIFY(read.hasTruth());
  }
  void writingTwiceGivesTheSameBytes() {
    const std::string base = test::temporaryDirectory("manifest-deterministic");
    writeDataset(base + "/a", makeDataset());
    writeDataset(base + "/b", makeDataset());
    for (const char* file : {"dataset.json", "scene.json", "stop_00.csv", "stop_02.csv"}) {
      QCOMPARE(test::readBytes(base + "/b/" + file), test::readBytes(base + "/a/" + file));
    }
    const std::string manifest = test::readBytes(base + "/a/dataset.json");
    QVERIFY(manifest.rfind("{\n  \"format\": \"pvgrid-dataset\",\n  \"version\": 1,", 0) == 0);
  }
  void aFailedRewriteLeavesTheOldDatasetAsItWas() {
    // A dataset written over an older one: when one of its files cannot be written (a folder in
    // the way of stop_02.csv, or a sweep that does not fit the sensor, found after the others
    // were written), none of the folder's files may change, and no temporary file stays.
    const std::string folder = test::temporaryDirectory("manifest-rewrite") + "/data";
    writeDataset(folder, makeDataset());
    const auto snapshot = [&] {
      std::map<std::string, std::string> files;
      for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        files[entry.path().filename().string()] =
            entry.is_directory() ? std::string("<folder>") : test::readBytes(entry.path().string());
      }
      return files;
    };
    Dataset other = makeDataset();
    other.name = "another";
    other.stops.push_back(other.stops.back());                        // a stop_03.csv too
    std::get<Sweep>(other.stops[2].data).lines[0].ranges.pop_back();  // stop 2 does not fit
    const auto before = snapshot();
    QVERIFY_EXCEPTION_THROWN(writeDataset(folder, other), InvalidArgument);
    QVERIFY(snapshot() == before);

    std::filesystem::remove(folder + "/stop_02.csv");
    std::filesystem::create_directory(folder + "/stop_02.csv");
    const auto with_folder = snapshot();
    QVERIFY_EXCEPTION_THROWN(checkDatasetWritable(folder, 3), FileError);
    QVERIFY_EXCEPTION_THROWN(writeDataset(folder, makeDataset()), FileError);
    QVERIFY(snapshot() == with_folder);
    checkDatasetWritable(folder, 2);  // stops 0 and 1 only: nothing in the way
  }
  void sensorKeysAreOptional() {
    const std::string folder = test::temporaryDirectory("manifest-defaults");
    test::writeText(folder + "/s.csv", "# pvgrid-sweep 1\ntime,tilt,r0,r1\n0,0,1,2\n");
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1, "sensor": {"beams": 2},
                        "stops": [{"sweep": "s.csv", "odometry": [1, 0, 0, 0, 0, 90]}]})");
    const Dataset d = readDatasetManifest(folder + "/dataset.json");
    QCOMPARE(d.sensor.beams, 2);
    QCOMPARE(d.sensor.range_max, SensorModel{}.range_max);
    QCOMPARE(d.stops[0].name, std::string("stop 0"));
    QVERIFY(
        d.stops[0].odometry.rotate(Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
    QCOMPARE(d.name, std::filesystem::path(folder).filename().string());  // no "name" key
  }
  void missingSweepNamesManifestStopAndFile() {
    const std::string folder = test::temporaryDirectory("manifest-missing");
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1,
                        "stops": [{"name": "first", "sweep": "gone.csv", "odometry": [0,0,0,0,0,0]}]})");
    const std::string message = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(message.find("gone.csv") != std::string::npos, message.c_str());
    QVERIFY2(message.find("dataset.json") != std::string::npos, message.c_str());
    QVERIFY2(message.find("stops[0] (\"first\")") != std::string::npos, message.c_str());
    QVERIFY2(message.find("does not exist") != std::string::npos, message.c_str());
    // A sweep that names a folder (".") is not a missing file.
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1,
                        "stops": [{"name": "first", "sweep": ".", "odometry": [0,0,0,0,0,0]}]})");
    const std::string folder_message = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(folder_message.find("' is not a file") != std::string::npos, folder_message.c_str());
  }
  void syntaxErrorsGiveLineAndColumn() {
    const std::string folder = test::temporaryDirectory("manifest-syntax");
    test::writeText(folder + "/dataset.json",
                    "{\n  \"format\": \"pvgrid-dataset\"\n  \"version\": 1\n}\n");
    const std::string message = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(message.find("dataset.json:3:3: expected valid JSON") != std::string::npos,
             message.c_str());
  }
  void wrongTypesNameTheKey() {
    const std::string folder = test::temporaryDirectory("manifest-types");
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1, "sensor": {"range_max": "far"},
                        "stops": []})");
    const std::string message = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(message.find("expected a number at 'sensor.range_max', found the string \"far\"") !=
                 std::string::npos,
             message.c_str());
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1, "sensr": {}, "stops": []})");
    const std::string typo = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(typo.find("unknown key \"sensr\"") != std::string::npos, typo.c_str());
  }
  void sweepFileMustMatchTheManifestSensor() {
    const std::string folder = test::temporaryDirectory("manifest-sensor");
    test::writeText(folder + "/s.csv", "# pvgrid-sweep 1\ntime,tilt,r0,r1\n0,0,1,2\n");
    test::writeText(folder + "/dataset.json",
                    R"({"format": "pvgrid-dataset", "version": 1, "sensor": {"beams": 3},
                        "stops": [{"sweep": "s.csv", "odometry": [0, 0, 0, 0, 0, 0]}]})");
    const std::string message = errorOf([&] { readDatasetManifest(folder); });
    QVERIFY2(message.find("s.csv: expected beams=3") != std::string::npos, message.c_str());
  }
};

PVGRID_IO_SUITE(TestDatasetManifest);
#include "TestDatasetManifest.moc"
