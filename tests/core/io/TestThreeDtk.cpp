#include <QtTest>

#include <filesystem>

#include <algorithm>
#include <cmath>
#include <map>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/ThreeDtk.h"

using namespace pvgrid;

namespace {

std::string realFolder() {
  return test::realDataPath("3dtk-nodding-laser");
}

/// The Hit, NoReturn and dropped counts of each scan, counted once from the raw files with
/// r = |p| in cm: dropped r < 18 (range_min), no return r > 3200 (range_max 32 m; the 3276.7 cm
/// no-return value appears as 3276.3-3277.0 after rounding of the coordinates), hits otherwise.
struct ScanCounts {
  std::size_t hits, no_returns, dropped;
};
constexpr ScanCounts kCounts[] = {{78005, 1492, 1863}, {78378, 1313, 1669}, {78164, 1618, 1578}};

}  // namespace

class TestThreeDtk : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (realFolder().empty())
      QSKIP("no ../shared/realdata");
  }
  void axesMapToPvgrid() {
    // 3DTK z forward -> pvgrid x; 3DTK x (sideways, right) -> pvgrid -y; 3DTK y up -> pvgrid z.
    QCOMPARE(fromThreeDtk(Eigen::Vector3d(0, 0, 100)), Eigen::Vector3d(1, 0, 0));
    QCOMPARE(fromThreeDtk(Eigen::Vector3d(100, 0, 0)), Eigen::Vector3d(0, -1, 0));
    QCOMPARE(fromThreeDtk(Eigen::Vector3d(0, 250, 0)), Eigen::Vector3d(0, 0, 2.5));
  }
  void folderHasThreeStopsInScanOrder() {
    const Dataset d = readThreeDtkFolder(realFolder());
    QCOMPARE(d.kind, DatasetKind::ThreeDtk);
    QCOMPARE(d.stops.size(), std::size_t(3));
    QCOMPARE(d.stops[0].name, std::string("scan000"));
    QCOMPARE(d.stops[2].name, std::string("scan002"));
    QCOMPARE(d.sensor.beams, 361);
    QVERIFY(!d.stops[0].hasSweep());
    for (const Stop& s : d.stops)
      QVERIFY(s.reference.has_value());
  }
  void pointCountsAfterConversion() {
    const SensorModel sensor = threeDtkSensor();
    for (int k = 0; k < 3; ++k) {
      const Cloud cloud =
          readThreeDtkScan(realFolder() + "/scan00" + std::to_string(k) + ".3d", sensor);
      QCOMPARE(cloud.hitCount(), kCounts[k].hits);
      QCOMPARE(cloud.noReturnCount(), kCounts[k].no_returns);
      QCOMPARE(cloud.size() + kCounts[k].dropped, std::size_t(81360));
      // The README: about 1,300-1,600 no-return values per scan (scan002 has 1,618 at 3276.x cm).
      QVERIFY(cloud.noReturnCount() >= 1300 && cloud.noReturnCount() <= 1650);
      // Invalid near readings are gone: no hit closer than range_min, no-returns at range_max.
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const float r = cloud.points[i].norm();
        if (cloud.kinds[i] == BeamKind::Hit) {
          QVERIFY(r >= sensor.range_min && r <= sensor.range_max);
        } else {
          QVERIFY(std::abs(r - sensor.range_max) < 1e-3);
        }
      }
    }
  }
  void coordinatesAreMetresRightHandedZUp() {
    const Cloud cloud = readThreeDtkScan(realFolder() + "/scan000.3d", threeDtkSensor());
    const Aabb box = cloud.hitBounds();
    const Eigen::Vector3d span = box.max - box.min;
    QVERIFY2(span.minCoeff() > 2.0 && span.maxCoeff() < 70.0, "metres, not centimetres");
    // z is up and the scanner stands about 0.5 m above the floor: of the hits 1-6 m away
    // (horizontally), a large share lies on the floor band z in [-0.6, -0.4] m, almost none below
    // it, and many above (walls, ceiling). Flipping z would mirror this.
    std::size_t n = 0, below = 0, floor_band = 0, above = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f& p = cloud.points[i];
      const float horizontal = std::hypot(p.x(), p.y());
      if (cloud.kinds[i] != BeamKind::Hit || horizontal < 1.0f || horizontal > 6.0f)
        continue;
      ++n;
      below += p.z() < -0.7f;
      floor_band += p.z() >= -0.6f && p.z() < -0.4f;
      above += p.z() > 0.7f;
    }
    qInfo("of %zu hits: %.4f below -0.7 m, %.3f on the floor band, %.3f above 0.7 m", n,
          double(below) / n, double(floor_band) / n, double(above) / n);
    QVERIFY(double(below) / n < 0.01);
    QVERIFY(double(floor_band) / n > 0.05);
    QVERIFY(double(above) / n > 0.2);
  }
  void poseTranslationIsAlongPvgridX() {
    const Pose p1 = readThreeDtkPose(realFolder() + "/scan001.pose");
    // scan001.pose: (-3.10605, -7.50803, 156.917) cm in 3DTK axes.
    QVERIFY(p1.position.isApprox(Eigen::Vector3d(1.56917, 0.0310605, -0.0750803), 1e-9));
    QVERIFY(radToDeg(p1.rotationDistance(Pose())) < 2.0);
  }
  void referenceAgreesWithOdometry() {
    const Dataset d = readThreeDtkFolder(realFolder());
    for (std::size_t k = 0; k < d.stops.size(); ++k) {
      const Pose odometry = d.odometryPose(k);
      const Pose& reference = *d.stops[k].reference;
      const double dt = odometry.translationDistance(reference);
      const double da = radToDeg(odometry.rotationDistance(reference));
      qInfo("stop %zu: |odometry - .frames| = %.2f cm, %.2f deg", k, 100 * dt, da);
      QVERIFY(dt < 0.05);
      QVERIFY(da < 2.0);
    }
    // U_1, U_2: about 1.57 m, then 1.81 m forward (pvgrid x).
    QVERIFY(std::abs(d.stops[1].odometry.position.x() - 1.569) < 0.01);
    QVERIFY(std::abs(d.stops[2].odometry.position.norm() - 1.812) < 0.01);
  }
  void eulerConventionMatchesTheFramesMatrix() {
    // scan002.frames line 1 is the odometry pose itself: with R = Rx Ry Rz (standard matrices)
    // both agree to the printed precision; R = Rz Ry Rx would differ by 1.6e-4 per element.
    const std::string dir = test::temporaryDirectory("3dtk-euler");
    test::writeText(dir + "/first.frames",
                    "0.999931 -0.00852203 0.00804747 0 0.00836378 0.999775 0.019498 0 "
                    "-0.00821182 -0.0194294 0.999778 0 -7.99848 -15.3529 337.973 1 0\n");
    const Pose frames = readThreeDtkFrames(dir + "/first.frames");
    const Pose pose = readThreeDtkPose(realFolder() + "/scan002.pose");
    QVERIFY(frames.translationDistance(pose) < 1e-9);
    QVERIFY(frames.rotationDistance(pose) < 1e-6);
  }
  void oldHeaderLineIsAccepted() {
    const std::string path = test::temporaryDirectory("3dtk-header") + "/scan007.3d";
    test::writeText(path, "360 x 225\n0 0 100\n0 -50 200\n5 5 5\n");
    const Cloud cloud = readThreeDtkScan(path, threeDtkSensor());
    QCOMPARE(cloud.size(), std::size_t(2));  // the 8.7 cm point is dropped
    QCOMPARE(cloud.points[1], Eigen::Vector3f(2.0f, 0.0f, -0.5f));
  }
  void aFolderNamedLikeAScanOrPoseIsAnError() {
    // Skipping it would silently drop a stop; a .pose folder is not a missing .pose.
    namespace fs = std::filesystem;
    const std::string dir = test::temporaryDirectory("3dtk-folders");
    test::writeText(dir + "/scan000.3d", "0 0 100\n0 -50 200\n");
    test::writeText(dir + "/scan000.pose", "0 0 0\n0 0 0\n");
    fs::create_directory(dir + "/scan001.3d");
    std::string message = test::errorOf([&] { readThreeDtkFolder(dir); });
    QVERIFY2(message.find("scan001.3d") != std::string::npos &&
                 message.find("named like a scan but is not a file") != std::string::npos,
             message.c_str());
    fs::remove(dir + "/scan001.3d");
    fs::remove(dir + "/scan000.pose");
    fs::create_directory(dir + "/scan000.pose");
    message = test::errorOf([&] { readThreeDtkFolder(dir); });
    QVERIFY2(message.find("scan000.pose") != std::string::npos &&
                 message.find("it is not a file") != std::string::npos,
             message.c_str());
  }
};

PVGRID_IO_SUITE(TestThreeDtk);
#include "TestThreeDtk.moc"
