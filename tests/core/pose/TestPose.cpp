#include <QtTest>

#include "pvgrid/Units.h"
#include "pvgrid/pose/Pose.h"

using pvgrid::degToRad;
using pvgrid::Pose;

class TestPose : public QObject {
  Q_OBJECT
 private slots:
  void yawRotatesXIntoY() {
    const Pose pose = Pose::fromXyzRpy(0, 0, 0, 0, 0, degToRad(90));
    const Eigen::Vector3d v = pose.rotate(Eigen::Vector3d::UnitX());
    QVERIFY(v.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  }
  void eulerOrderIsZyx() {
    const double roll = 0.3, pitch = -0.4, yaw = 1.1;
    const Pose pose = Pose::fromXyzRpy(1, 2, 3, roll, pitch, yaw);
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    QVERIFY(pose.orientation.toRotationMatrix().isApprox(expected, 1e-12));
  }
  void vectorRoundTrip() {
    pvgrid::Vector6d v;
    v << 1.5, -2.0, 0.25, 0.1, -0.7, 2.9;
    const pvgrid::Vector6d back = Pose::fromVector(v).toVector();
    QVERIFY2((back - v).cwiseAbs().maxCoeff() < 1e-12, "x,y,z,roll,pitch,yaw must round-trip");
  }
  void composeThenBetweenGivesMotion() {
    const Pose a = Pose::fromXyzRpy(1, 0, 0, 0, 0, degToRad(90));
    const Pose motion = Pose::fromXyzRpy(2, 0, 0, 0, 0, 0);
    const Pose b = a.compose(motion);
    // Moving 2 m forward after turning left by 90 degrees goes along +y.
    QVERIFY(b.position.isApprox(Eigen::Vector3d(1, 2, 0), 1e-12));
    const Pose recovered = Pose::between(a, b);
    QVERIFY(recovered.position.isApprox(motion.position, 1e-12));
    QVERIFY(recovered.rotationDistance(motion) < 1e-12);
  }
  void inverseUndoesTransform() {
    const Pose pose = Pose::fromXyzRpy(0.3, -1.2, 2.0, 0.2, 0.1, -0.5);
    const Eigen::Vector3d p(4, 5, 6);
    QVERIFY(pose.inverse().transformPoint(pose.transformPoint(p)).isApprox(p, 1e-12));
  }
  void interpolationIsLinearAndSlerp() {
    const Pose a = Pose::fromXyzRpy(0, 0, 0, 0, 0, 0);
    const Pose b = Pose::fromXyzRpy(2, 4, 0, 0, 0, degToRad(90));
    const Pose mid = pvgrid::interpolate(a, b, 0.5);
    QVERIFY(mid.position.isApprox(Eigen::Vector3d(1, 2, 0), 1e-12));
    QCOMPARE(mid.toVector()[5], degToRad(45));
  }
};

QTEST_APPLESS_MAIN(TestPose)
#include "TestPose.moc"
