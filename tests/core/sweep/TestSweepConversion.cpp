#include <QtTest>

#include <cmath>
#include <limits>

#include "pvgrid/Units.h"
#include "pvgrid/sweep/SweepConversion.h"

using namespace pvgrid;

namespace {

/// A sweep of one line whose ranges are all `range` except where set.
Sweep oneLineSweep(const SensorModel& sensor, float range, double tilt) {
  Sweep sweep;
  SweepLine line;
  line.time = 0.0;
  line.tilt = tilt;
  line.ranges.assign(sensor.beams, range);
  sweep.lines.push_back(line);
  return sweep;
}

}  // namespace

class TestSweepConversion : public QObject {
  Q_OBJECT
 private slots:
  void hokuyoDefaultsMatchDatasheet() {
    const SensorModel s = SensorModel::hokuyoUtm30lx();
    QCOMPARE(s.beams, 1081);
    QVERIFY(std::abs(radToDeg(s.angleOf(0)) + 135.0) < 1e-9);
    QVERIFY(std::abs(radToDeg(s.angleOf(540))) < 1e-9);
    QVERIFY(std::abs(radToDeg(s.angleOf(1080)) - 135.0) < 1e-9);
    QCOMPARE(s.rangeSigma(5.0), 0.010);
    QCOMPARE(s.rangeSigma(20.0), 0.030);
  }
  void sickIsOnlyOtherNumbers() {
    const SensorModel s = SensorModel::sickLms();
    QCOMPARE(s.beams, 361);
    QVERIFY(std::abs(radToDeg(s.angleMax()) - 90.0) < 1e-9);
    s.validate();
  }
  void readingsAreClassified() {
    const SensorModel s;
    QCOMPARE(s.classify(0.0), BeamKind::NoReturn);
    QCOMPARE(s.classify(std::numeric_limits<double>::quiet_NaN()), BeamKind::NoReturn);
    QCOMPARE(s.classify(31.0), BeamKind::NoReturn);
    QCOMPARE(s.classify(0.05), BeamKind::Invalid);
    QCOMPARE(s.classify(2.0), BeamKind::Hit);
  }
  void straightAheadBeamAtZeroTilt() {
    const SensorModel s;
    const Cloud cloud = sweepToCloud(oneLineSweep(s, 2.0f, 0.0), s);
    QCOMPARE(cloud.size(), std::size_t(1081));
    QVERIFY(cloud.points[540].isApprox(Eigen::Vector3f(2, 0, 0), 1e-5f));
    const double a = degToRad(-135.0);
    QVERIFY(cloud.points[0].isApprox(Eigen::Vector3f(2 * std::cos(a), 2 * std::sin(a), 0), 1e-5f));
  }
  void recordedTiltRotatesAboutTiltAxis() {
    const SensorModel s;
    // Tilting the scan plane by +90 degrees about y takes the forward beam (x) to -z.
    const Cloud cloud = sweepToCloud(oneLineSweep(s, 2.0f, degToRad(90.0)), s);
    QVERIFY(cloud.points[540].isApprox(Eigen::Vector3f(0, 0, -2), 1e-5f));
  }
  void tiltIsInterpolatedPerBeamTime() {
    SensorModel s;
    Sweep sweep = oneLineSweep(s, 1.0f, std::numeric_limits<double>::quiet_NaN());
    sweep.t_initial = 0.0;
    sweep.t_final = 1.0;
    sweep.phi_start = 0.0;
    sweep.phi_end = 1.0;  // 1 rad per second
    const Cloud cloud = sweepToCloud(sweep, s);
    const double t = 540 * s.beam_time_increment;
    QVERIFY(std::abs(sweep.tiltAt(0, t) - t) < 1e-12);
    const Eigen::Vector3f expected(std::cos(t), 0.0f, -std::sin(t));
    QVERIFY(cloud.points[540].isApprox(expected, 1e-5f));
  }
  void noReturnKeptAsFreeRayAndInvalidDropped() {
    const SensorModel s;
    Sweep sweep = oneLineSweep(s, 3.0f, 0.0);
    sweep.lines[0].ranges[540] = 0.0f;   // no return
    sweep.lines[0].ranges[541] = 0.05f;  // below range_min: dropped
    const Cloud cloud = sweepToCloud(sweep, s);
    QCOMPARE(cloud.size(), std::size_t(1080));
    QCOMPARE(cloud.noReturnCount(), std::size_t(1));
    QCOMPARE(cloud.kinds[540], BeamKind::NoReturn);
    QVERIFY(std::abs(cloud.points[540].norm() - 30.0f) < 1e-4f);
  }
  void rayOriginIsTheOpticalCentre() {
    SensorModel s;
    s.optical_offset = Eigen::Vector3d(0, 0, 0.1);
    s.mount = Pose::fromXyzRpy(0, 0, 0.5, 0, 0, 0);
    const Cloud cloud = sweepToCloud(oneLineSweep(s, 2.0f, degToRad(90.0)), s);
    // o = (0,0,0.1) rotated by Ry(90) is (0.1,0,0); the mount lifts it by 0.5.
    QVERIFY(cloud.origins[540].isApprox(Eigen::Vector3f(0.1f, 0, 0.5f), 1e-5f));
    QVERIFY(cloud.points[540].isApprox(Eigen::Vector3f(0.1f, 0, -1.5f), 1e-5f));
  }
  void deskewMovesLateBeamsWithTheRobot() {
    SensorModel s;
    s.beam_time_increment = 0.0;
    Sweep sweep;
    sweep.t_initial = 0.0;
    sweep.t_final = 1.0;
    for (double t : {0.0, 1.0}) {
      SweepLine line;
      line.time = t;
      line.tilt = 0.0;
      line.ranges.assign(s.beams, 2.0f);
      sweep.lines.push_back(line);
    }
    sweep.pose_initial = Pose::fromXyzRpy(5, 0, 0, 0, 0, 0);
    sweep.pose_final = Pose::fromXyzRpy(6, 0, 0, 0, 0, 0);
    const Cloud cloud = sweepToCloud(sweep, s);
    QVERIFY(cloud.points[540].isApprox(Eigen::Vector3f(2, 0, 0), 1e-5f));
    QVERIFY(cloud.points[1081 + 540].isApprox(Eigen::Vector3f(3, 0, 0), 1e-5f));
    QVERIFY(cloud.origins[1081 + 540].isApprox(Eigen::Vector3f(1, 0, 0), 1e-5f));
    SweepConversionOptions off;
    off.deskew = false;
    QVERIFY(
        sweepToCloud(sweep, s, off).points[1081 + 540].isApprox(Eigen::Vector3f(2, 0, 0), 1e-5f));
  }
};

QTEST_APPLESS_MAIN(TestSweepConversion)
#include "TestSweepConversion.moc"
