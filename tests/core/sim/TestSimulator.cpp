#include <QtTest>

#include <cmath>
#include <vector>

#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetManifest.h"
#include "pvgrid/sim/Random.h"
#include "pvgrid/sim/SceneRayCaster.h"
#include "pvgrid/sim/Simulator.h"
#include "pvgrid/sweep/SweepConversion.h"

using namespace pvgrid;

namespace {

/// An 8 x 6 x 2.6 m room with its corner at the origin.
Aabb boxRoom() {
  Aabb room;
  room.min = Eigen::Vector3d(0.0, 0.0, 0.0);
  room.max = Eigen::Vector3d(8.0, 6.0, 2.6);
  return room;
}

SceneBox makeBox(double x, double y, double z, double sx, double sy, double sz,
                 double yaw_deg = 0.0) {
  SceneBox box;
  box.center = Eigen::Vector3d(x, y, z);
  box.size = Eigen::Vector3d(sx, sy, sz);
  box.yaw = degToRad(yaw_deg);
  return box;
}

/// The room with stacked and rotated boxes, two stops, and a short sweep.
Scene smallBoxRoom() {
  Scene scene;
  scene.room = boxRoom();
  scene.boxes = {makeBox(4.0, 2.0, 0.25, 0.6, 0.4, 0.5, 20.0),
                 makeBox(4.0, 2.0, 0.75, 0.5, 0.4, 0.5, 35.0),  // stacked, rotated differently
                 makeBox(6.0, 4.5, 0.3, 0.8, 0.6, 0.6, -15.0),
                 makeBox(2.5, 5.0, 0.2, 0.4, 0.4, 0.4)};
  scene.stops = {Pose::fromXyzRpy(1.5, 2.5, 0.0, 0.0, 0.0, 0.0),
                 Pose::fromXyzRpy(2.3, 2.8, 0.0, 0.0, 0.0, degToRad(5.0))};
  scene.sweep.lines = 31;
  return scene;
}

Scene noiseFree(Scene scene) {
  scene.noise.range_sigma = 0.0;
  scene.noise.dropout = 0.0;
  scene.noise.odometry_epsilon = 0.0;
  return scene;
}

double standardDeviation(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values)
    mean += v;
  mean /= values.size();
  double sum = 0.0;
  for (double v : values)
    sum += (v - mean) * (v - mean);
  return std::sqrt(sum / (values.size() - 1));
}

}  // namespace

class TestSimulator : public QObject {
  Q_OBJECT
 private slots:
  void randomIsDeterministicAndUniform() {
    Random a(42);
    Random b(42);
    Random c(43);
    bool differs = false;
    double sum = 0.0;
    for (int i = 0; i < 10000; ++i) {
      const double u = a.uniform();
      QCOMPARE(u, b.uniform());
      differs = differs || u != c.uniform();
      QVERIFY(u >= 0.0 && u < 1.0);
      sum += u;
    }
    QVERIFY(differs);
    QVERIFY(std::abs(sum / 10000 - 0.5) < 0.01);
    // splitmix64's first output for seed 0 (reference value of the published algorithm).
    std::uint64_t state = 0;
    QCOMPARE(splitMix64(state), std::uint64_t(0xe220a8397b1dcdafULL));
  }
  void normalDeviatesHaveUnitSpread() {
    Random random(7);
    std::vector<double> values(40000);
    for (auto& v : values)
      v = random.normal();
    double mean = 0.0;
    for (double v : values)
      mean += v;
    QVERIFY(std::abs(mean / values.size()) < 0.02);
    QVERIFY(std::abs(standardDeviation(values) - 1.0) < 0.02);
  }

  void raysInsideTheRoomReachWallsFloorAndCeilingExactly() {
    Scene scene;
    scene.room = boxRoom();
    const SceneRayCaster caster(scene);
    const Eigen::Vector3d o(2.0, 3.0, 1.0);
    const struct {
      Eigen::Vector3d direction;
      double distance;
      Eigen::Vector3d normal;
    } cases[] = {
        {Eigen::Vector3d::UnitX(), 6.0, -Eigen::Vector3d::UnitX()},
        {-Eigen::Vector3d::UnitX(), 2.0, Eigen::Vector3d::UnitX()},
        {Eigen::Vector3d::UnitY(), 3.0, -Eigen::Vector3d::UnitY()},
        {-Eigen::Vector3d::UnitZ(), 1.0, Eigen::Vector3d::UnitZ()},
        {Eigen::Vector3d::UnitZ(), 1.6, -Eigen::Vector3d::UnitZ()},
        {Eigen::Vector3d(1, 1, 0).normalized(), 3.0 * std::sqrt(2.0), -Eigen::Vector3d::UnitY()}};
    for (const auto& c : cases) {
      const auto hit = caster.cast(o, c.direction);
      QVERIFY(hit);
      QVERIFY(std::abs(hit->distance - c.distance) < 1e-12);
      QCOMPARE(hit->surface, kRoomSurface);
      QVERIFY(hit->normal.isApprox(c.normal));
    }
    QVERIFY(!caster.cast(o, Eigen::Vector3d::UnitX(), 5.9));  // beyond max_distance
  }
  void rotatedBoxIsHitAtTheAnalyticDistance() {
    Scene scene;
    scene.boxes = {makeBox(5.0, 0.0, 0.0, 1.0, 1.0, 1.0, 30.0)};
    const SceneRayCaster caster(scene);
    // Entry where |(x - 5) cos 30| = 0.5: x = 5 - 0.5 / cos 30 deg, through the face normal -e_x'.
    const auto hit = caster.cast(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX());
    QVERIFY(hit);
    QVERIFY(std::abs(hit->distance - (5.0 - 0.5 / std::cos(degToRad(30.0)))) < 1e-12);
    QCOMPARE(hit->surface, 0);
    const Eigen::Vector3d expected_normal(-std::cos(degToRad(30.0)), -std::sin(degToRad(30.0)), 0);
    QVERIFY(hit->normal.isApprox(expected_normal, 1e-12));

    // Yawed by 90 degrees, a 2 x 1 box spans +-1 m across the ray and +-0.5 m along it.
    scene.boxes = {makeBox(5.0, 0.0, 0.0, 2.0, 1.0, 1.0, 90.0)};
    const SceneRayCaster turned(scene);
    const auto inside = turned.cast(Eigen::Vector3d(0, 0.9, 0), Eigen::Vector3d::UnitX());
    QVERIFY(inside);
    QVERIFY(std::abs(inside->distance - 4.5) < 1e-12);
    QVERIFY(!turned.cast(Eigen::Vector3d(0, 1.1, 0), Eigen::Vector3d::UnitX()));
    QVERIFY(!turned.cast(Eigen::Vector3d(0, 0, 0.6), Eigen::Vector3d::UnitX()));  // over it
  }
  void nearestOfSeveralSurfacesWins() {
    Scene scene;
    scene.room = boxRoom();
    scene.boxes = {makeBox(6.0, 3.0, 0.5, 1.0, 1.0, 1.0),
                   makeBox(4.0, 3.0, 0.5, 0.5, 0.5, 1.0, 45.0),
                   makeBox(4.0, 3.0, 1.5, 0.6, 0.6, 0.6)};
    const SceneRayCaster caster(scene);
    const Eigen::Vector3d o(1.0, 3.0, 0.5);
    const auto hit = caster.cast(o, Eigen::Vector3d::UnitX());
    QVERIFY(hit);
    QCOMPARE(hit->surface, 1);  // the rotated box at x = 4 shows its edge: 4 - 0.25 * sqrt 2
    QVERIFY(std::abs(hit->distance - (3.0 - 0.25 * std::sqrt(2.0))) < 1e-12);
    // Above the rotated box, the stacked box in front wins over the far one and the wall.
    const auto high = caster.cast(Eigen::Vector3d(1.0, 3.0, 1.5), Eigen::Vector3d::UnitX());
    QVERIFY(high);
    QCOMPARE(high->surface, 2);
    QVERIFY(std::abs(high->distance - 2.7) < 1e-12);
    // Starting inside a box, its far face is seen.
    const auto from_inside = caster.cast(Eigen::Vector3d(6.0, 3.0, 0.5), Eigen::Vector3d::UnitX());
    QVERIFY(from_inside);
    QCOMPARE(from_inside->surface, 0);
    QVERIFY(std::abs(from_inside->distance - 0.5) < 1e-12);
  }
  void distanceToSurfaceMeasuresBoxesAndRoom() {
    Scene scene;
    scene.room = boxRoom();
    scene.boxes = {makeBox(4.0, 3.0, 0.5, 1.0, 1.0, 1.0, 90.0)};
    const SceneRayCaster caster(scene);
    QVERIFY(std::abs(caster.distanceToSurface(Eigen::Vector3d(4.0, 3.0, 2.0)) - 0.6) < 1e-12);
    QVERIFY(std::abs(caster.distanceToSurface(Eigen::Vector3d(2.8, 3.0, 0.9)) - 0.7) < 1e-12);
    QVERIFY(std::abs(caster.distanceToSurface(Eigen::Vector3d(4.5, 3.0, 0.5))) < 1e-12);
    QVERIFY(std::abs(caster.distanceToSurface(Eigen::Vector3d(0.0, 1.0, 1.0))) < 1e-12);
  }

  void plannedSweepInterpolatesTiltPerBeam() {
    const SensorModel sensor = sampleSensor();
    SweepPlan plan;
    plan.lines = 121;
    const Sweep sweep = plannedSweep(plan, sensor);
    QCOMPARE(sweep.lines.size(), std::size_t(121));
    QCOMPARE(sweep.t_initial, 0.0);
    QVERIFY(std::abs(sweep.t_final - (120 * 0.025 + 1080 * 0.025 / 1440)) < 1e-12);
    QVERIFY(std::abs(sweep.lines[7].time - 7 * 0.025) < 1e-15);
    QVERIFY(!sweep.lines[7].hasTilt());
    QVERIFY(std::abs(sweep.tiltAt(0, 0.0) - plan.tilt_start) < 1e-15);
    QVERIFY(std::abs(sweep.tiltAt(120, sweep.t_final) - plan.tilt_end) < 1e-12);
  }
  void noiseFreeSweepsConvertOntoSceneSurfaces() {
    const Scene scene = noiseFree(smallBoxRoom());
    const Dataset dataset = simulateDataset(scene, SimulationOptions{});
    const SceneRayCaster caster(scene);
    QCOMPARE(dataset.stops.size(), std::size_t(2));
    for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
      const Stop& stop = dataset.stops[k];
      QVERIFY(stop.hasSweep());
      QVERIFY(stop.truth);
      const Cloud cloud = sweepToCloud(std::get<Sweep>(stop.data), dataset.sensor);
      const Cloud world = cloud.transformed(*stop.truth);
      // The room is closed and nothing drops out: every one of 31 x 1081 beams hits.
      QCOMPARE(world.hitCount(), std::size_t(31 * 1081));
      double worst = 0.0;
      for (std::size_t b = 0; b < world.size(); ++b) {
        worst = std::max(worst, caster.distanceToSurface(world.points[b].cast<double>()));
        // Ray origins are the optical centre: 0.44 m above the floor at zero tilt, 0.4 + 0.04 cos.
        QVERIFY(world.origins[b].z() > 0.42f && world.origins[b].z() < 0.441f);
      }
      QVERIFY2(worst < 1e-3, qPrintable(QString("worst distance %1 m").arg(worst)));
    }
    // Without noise, the odometry is the true motion (up to the 1e-4 floor).
    QVERIFY(dataset.stops[0].odometry.isometry().isApprox(scene.stops[0].isometry()));
    const Pose u1 = Pose::between(scene.stops[0], scene.stops[1]);
    QVERIFY(dataset.stops[1].odometry.translationDistance(u1) < 1e-3);
    QVERIFY(dataset.scene);
    QCOMPARE(dataset.scene->boxes.size(), scene.boxes.size());
  }
  void sameSeedGivesIdenticalDatasetsAndAnotherSeedDiffers() {
    const Scene scene = smallBoxRoom();
    SimulationOptions options;
    options.seed = 2026;
    const Dataset a = simulateDataset(scene, options);
    const Dataset b = simulateDataset(scene, options);
    options.seed = 2027;
    const Dataset c = simulateDataset(scene, options);
    std::size_t differing = 0;
    for (std::size_t k = 0; k < a.stops.size(); ++k) {
      const Sweep& sa = std::get<Sweep>(a.stops[k].data);
      const Sweep& sb = std::get<Sweep>(b.stops[k].data);
      const Sweep& sc = std::get<Sweep>(c.stops[k].data);
      for (std::size_t i = 0; i < sa.lines.size(); ++i) {
        QVERIFY(sa.lines[i].ranges == sb.lines[i].ranges);
        for (std::size_t j = 0; j < sa.lines[i].ranges.size(); ++j) {
          differing += sa.lines[i].ranges[j] != sc.lines[i].ranges[j];
        }
      }
      QVERIFY(a.stops[k].odometry.toVector() == b.stops[k].odometry.toVector());
    }
    QVERIFY(differing > 10000);
    QVERIFY(a.stops[1].odometry.toVector() != c.stops[1].odometry.toVector());
  }
  void rangesAreMillimetresWithTheSensorSigma() {
    const Scene scene = smallBoxRoom();
    const Dataset clean = simulateDataset(noiseFree(scene), SimulationOptions{});
    Scene noisy_scene = scene;
    noisy_scene.noise.dropout = 0.0;
    const Dataset noisy = simulateDataset(noisy_scene, SimulationOptions{});
    std::vector<double> residuals;
    for (std::size_t k = 0; k < clean.stops.size(); ++k) {
      const Sweep& a = std::get<Sweep>(clean.stops[k].data);
      const Sweep& b = std::get<Sweep>(noisy.stops[k].data);
      for (std::size_t i = 0; i < a.lines.size(); ++i) {
        for (std::size_t j = 0; j < a.lines[i].ranges.size(); ++j) {
          const double r = b.lines[i].ranges[j];
          QVERIFY(std::abs(r * 1000.0 - std::round(r * 1000.0)) < 1e-3);
          residuals.push_back(r - a.lines[i].ranges[j]);
        }
      }
    }
    // Sensor model: sigma 10 mm below 10 m (every range in this room); rounding adds ~0.3 mm.
    QVERIFY(std::abs(standardDeviation(residuals) - 0.010) < 0.0005);
  }
  void odometryNoiseSpreadIsEpsilonTimesTheMotion() {
    const Pose command = Pose::fromXyzRpy(0.8, -0.3, 0.0, 0.0, 0.0, degToRad(6.0));
    const double epsilon = 0.04;
    SimulationOptions options;
    Random random(99);
    std::vector<std::vector<double>> components(6);
    for (int n = 0; n < 20000; ++n) {
      const Vector6d v = noisyOdometry(command, epsilon, options, random).toVector();
      for (int c = 0; c < 6; ++c)
        components[c].push_back(v[c]);
    }
    const Vector6d u = command.toVector();
    for (int c = 0; c < 6; ++c) {
      const double expected = std::max(epsilon * std::abs(u[c]), 1e-4);
      const double measured = standardDeviation(components[c]);
      QVERIFY2(std::abs(measured / expected - 1.0) < 0.03,
               qPrintable(QString("component %1: %2 vs %3").arg(c).arg(measured).arg(expected)));
    }
  }
  void dropoutShareMatchesTheOption() {
    Scene scene;
    scene.room = boxRoom();
    scene.stops = {Pose::fromXyzRpy(4.0, 3.0, 0.0, 0.0, 0.0, 0.0)};
    scene.sweep.lines = 41;
    scene.noise.dropout = 0.1;
    const Dataset dataset = simulateDataset(scene, SimulationOptions{});
    const Sweep& sweep = std::get<Sweep>(dataset.stops[0].data);
    std::size_t zeros = 0;
    for (const SweepLine& line : sweep.lines) {
      for (float r : line.ranges)
        zeros += r == 0.0f;
    }
    const double share = static_cast<double>(zeros) / sweep.readingCount();
    // 44321 beams: the share's standard deviation is 0.0014; 0.006 is over 4 of them.
    QVERIFY2(std::abs(share - 0.1) < 0.006, qPrintable(QString::number(share)));
  }
  void missesAreNoReturnAndNearReadingsAreReportedAsIs() {
    Scene scene;  // open space, one box 5 cm in front of the optical centre
    scene.boxes = {makeBox(0.55, 0.0, 0.0, 1.0, 4.0, 4.0)};
    scene.stops = {Pose::identity()};
    scene.sweep.lines = 2;
    scene.sweep.tilt_start = 0.0;
    scene.sweep.tilt_end = 0.0;
    scene = noiseFree(scene);
    SimulationOptions options;
    options.sensor.mount = Pose::identity();
    options.sensor.optical_offset.setZero();
    const Dataset dataset = simulateDataset(scene, options);
    const Sweep& sweep = std::get<Sweep>(dataset.stops[0].data);
    QCOMPARE(sweep.lines[0].ranges[540], 0.05f);
    QCOMPARE(options.sensor.classify(sweep.lines[0].ranges[540]), BeamKind::Invalid);
    QCOMPARE(sweep.lines[0].ranges[0], 0.0f);  // -135 deg: open space, no return
    QCOMPARE(sweep.lines[0].ranges[1080], 0.0f);
  }
  void writtenDatasetReadsBackEqual() {
    SimulationOptions options;
    options.seed = 11;
    const Dataset dataset = simulateDataset(smallBoxRoom(), options);
    const std::string folder = test::temporaryDirectory("sim-roundtrip") + "/data";
    writeDataset(folder, dataset);
    const Dataset back = readDatasetManifest(folder);
    QCOMPARE(back.stops.size(), dataset.stops.size());
    QVERIFY(back.scene);
    QVERIFY(back.sensor.mount.isometry().isApprox(dataset.sensor.mount.isometry()));
    QVERIFY(back.sensor.optical_offset == dataset.sensor.optical_offset);
    for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
      const Sweep& a = std::get<Sweep>(dataset.stops[k].data);
      QVERIFY(back.stops[k].hasSweep());
      const Sweep& b = std::get<Sweep>(back.stops[k].data);
      QCOMPARE(b.t_initial, a.t_initial);
      QCOMPARE(b.t_final, a.t_final);
      QCOMPARE(b.phi_start, a.phi_start);
      QCOMPARE(b.phi_end, a.phi_end);
      QCOMPARE(b.lines.size(), a.lines.size());
      for (std::size_t i = 0; i < a.lines.size(); ++i) {
        QCOMPARE(b.lines[i].time, a.lines[i].time);
        QVERIFY(!b.lines[i].hasTilt());
        QVERIFY(b.lines[i].ranges == a.lines[i].ranges);  // millimetres survive exactly
      }
      QVERIFY(back.stops[k].truth);
      QVERIFY(back.stops[k].truth->translationDistance(*dataset.stops[k].truth) < 1e-12);
      QVERIFY(back.stops[k].odometry.rotationDistance(dataset.stops[k].odometry) < 1e-12);
    }
  }
  void unusableScenesAreRejected() {
    Scene scene = smallBoxRoom();
    scene.stops.clear();
    QVERIFY_EXCEPTION_THROWN(simulateDataset(scene, SimulationOptions{}), InvalidArgument);
    scene = smallBoxRoom();
    scene.noise.dropout = 1.5;
    QVERIFY_EXCEPTION_THROWN(simulateDataset(scene, SimulationOptions{}), InvalidArgument);
  }
};

QTEST_APPLESS_MAIN(TestSimulator)
#include "TestSimulator.moc"
