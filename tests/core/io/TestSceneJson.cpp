#include <QtTest>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/SceneJson.h"

using namespace pvgrid;
using pvgrid::test::errorOf;

class TestSceneJson : public QObject {
  Q_OBJECT
 private slots:
  void sceneRoundTrips() {
    Scene scene;
    Aabb room;
    room.extend(Eigen::Vector3d(-6, -5, 0));
    room.extend(Eigen::Vector3d(6, 5, 2.8));
    scene.room = room;
    scene.boxes.push_back({Eigen::Vector3d(1, 1, 0.5), Eigen::Vector3d(0.5, 2, 1), degToRad(45)});
    scene.boxes.push_back({Eigen::Vector3d(-2, 3, 1), Eigen::Vector3d(1, 1, 2), 0.0});
    scene.stops.push_back(Pose::fromXyzRpy(0, 0, 0.4, 0, 0, 0));
    scene.stops.push_back(Pose::fromXyzRpy(1.5, 0.2, 0.4, 0, 0, degToRad(20)));
    scene.sweep.lines = 91;
    scene.sweep.tilt_start = degToRad(-30);
    scene.noise.dropout = 0.01;
    scene.noise.range_sigma = 0.02;
    const std::string path = test::temporaryDirectory("scene-roundtrip") + "/scene.json";
    writeSceneJson(path, scene);
    const Scene read = readSceneJson(path);
    QVERIFY(read.room.has_value());
    QCOMPARE(read.room->min, scene.room->min);
    QCOMPARE(read.room->max, scene.room->max);
    QCOMPARE(read.boxes.size(), std::size_t(2));
    QCOMPARE(read.boxes[0].size, scene.boxes[0].size);
    QVERIFY(std::abs(read.boxes[0].yaw - scene.boxes[0].yaw) < 1e-15);
    QCOMPARE(read.stops.size(), std::size_t(2));
    QVERIFY(read.stops[1].translationDistance(scene.stops[1]) < 1e-12);
    QVERIFY(read.stops[1].rotationDistance(scene.stops[1]) < 1e-12);
    QCOMPARE(read.sweep.lines, 91);
    QVERIFY(std::abs(read.sweep.tilt_start - scene.sweep.tilt_start) < 1e-15);
    QCOMPARE(read.noise.dropout, 0.01);
    QCOMPARE(read.noise.range_sigma, 0.02);
    QCOMPARE(read.noise.odometry_epsilon, scene.noise.odometry_epsilon);
  }
  void optionalKeysTakeTheStructDefaults() {
    const Scene scene =
        parseSceneJson(R"({"boxes": [], "stops": [{"pose": [0,0,0,0,0,0]}]})", "s.json");
    QVERIFY(!scene.room.has_value());
    QCOMPARE(scene.sweep.lines, SweepPlan{}.lines);
    QCOMPARE(scene.sweep.tilt_end, SweepPlan{}.tilt_end);
    QCOMPARE(scene.noise.dropout, SceneNoise{}.dropout);
    const Scene boxed = parseSceneJson(
        R"({"boxes": [{"center": [1,2,3], "size": [1,1,1]}], "stops": []})", "s.json");
    QCOMPARE(boxed.boxes[0].yaw, 0.0);
  }
  void validationNamesTheKeyPath() {
    const auto message = [](const char* text) {
      return errorOf([&] { parseSceneJson(text, "room.json"); });
    };
    const std::string size = message(
        R"({"boxes": [{"center": [0,0,0], "size": [1,1,1]}, {"center": [0,0,0], "size": [1,-2,1]}],
            "stops": []})");
    QVERIFY2(
        size.find(
            "room.json: expected a size > 0 (metres) at 'boxes[1].size[1]', found the number -2") !=
            std::string::npos,
        size.c_str());
    const std::string room =
        message(R"({"room": {"min": [0,0,0], "max": [1,1,0]}, "boxes": [], "stops": []})");
    QVERIFY2(
        room.find("min < max") != std::string::npos && room.find("axis z") != std::string::npos,
        room.c_str());
    const std::string lines = message(R"({"boxes": [], "stops": [], "sweep": {"lines": 1}})");
    QVERIFY2(lines.find("'sweep.lines'") != std::string::npos, lines.c_str());
    const std::string stops = message(R"({"boxes": []})");
    QVERIFY2(stops.find("at 'stops', found no such key") != std::string::npos, stops.c_str());
    const std::string pose = message(R"({"boxes": [], "stops": [{"pose": [0,0,0]}]})");
    QVERIFY2(pose.find("'stops[0].pose'") != std::string::npos, pose.c_str());
    const std::string typo = message(R"({"boxes": [], "stops": [], "sweep": {"tilt_start": -40}})");
    QVERIFY2(typo.find("unknown key \"tilt_start\"") != std::string::npos, typo.c_str());
  }
};

PVGRID_IO_SUITE(TestSceneJson);
#include "TestSceneJson.moc"
