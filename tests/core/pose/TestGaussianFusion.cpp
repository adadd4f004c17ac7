#include <QtTest>

#include <cmath>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/pose/GaussianFusion.h"
#include "pvgrid/pose/PoseTangent.h"

using namespace pvgrid;

namespace {

Vector6d vector6(double a, double b, double c, double d, double e, double f) {
  Vector6d v;
  v << a, b, c, d, e, f;
  return v;
}

double maxAbs(const Eigen::MatrixXd& m) {
  return m.cwiseAbs().maxCoeff();
}

}  // namespace

class TestGaussianFusion : public QObject {
  Q_OBJECT
 private slots:
  void scalarFusionMatchesTheThesisFormulaByHand() {
    // mu_1 = 1, sigma_1 = 0.1; mu_2 = 2, sigma_2 = 0.2:
    // mu_new = (0.04 * 1 + 0.01 * 2) / 0.05 = 1.2, sigma_new^2 = 0.01 * 0.04 / 0.05 = 0.008.
    const Gaussian1d fused = fuseGaussians({1.0, 0.01}, {2.0, 0.04});
    QVERIFY(std::abs(fused.mean - 1.2) < 1e-12);
    QVERIFY(std::abs(fused.variance - 0.008) < 1e-12);
  }
  void scalarFusionWithAnExactValueKeepsIt() {
    const Gaussian1d fused = fuseGaussians({3.0, 0.0}, {5.0, 1.0});
    QCOMPARE(fused.mean, 3.0);
    QCOMPARE(fused.variance, 0.0);
  }
  void scalarFusionRejectsNegativeOrTwoZeroVariances() {
    QVERIFY_EXCEPTION_THROWN(fuseGaussians({0.0, -1.0}, {0.0, 1.0}), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(fuseGaussians({0.0, 0.0}, {1.0, 0.0}), InvalidArgument);
  }
  void kalmanUpdateReducesToScalarFormulaForDiagonalCovariances() {
    const Vector6d s1 = vector6(0.1, 0.2, 0.3, 0.01, 0.02, 0.03);
    const Vector6d s2 = vector6(0.2, 0.1, 0.3, 0.02, 0.01, 0.03);
    PoseWithCovariance prior = PoseWithCovariance::fromSigmas(Pose::identity(), s1);
    prior.mean.position = Eigen::Vector3d(1.0, -2.0, 0.5);
    PoseWithCovariance measurement =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(2.0, -1.0, 1.5, 0, 0, 0), s2);
    const PoseFusion fusion = fusePoses(prior, measurement);
    for (int i = 0; i < 3; ++i) {
      const Gaussian1d expected = fuseGaussians({prior.mean.position[i], s1[i] * s1[i]},
                                                {measurement.mean.position[i], s2[i] * s2[i]});
      QVERIFY(std::abs(fusion.posterior.mean.position[i] - expected.mean) < 1e-12);
      QVERIFY(std::abs(fusion.posterior.covariance(i, i) - expected.variance) < 1e-12);
    }
    // Off-diagonal terms stay zero, the rotations keep the common (identity) orientation.
    Matrix6d off = fusion.posterior.covariance;
    off.diagonal().setZero();
    QVERIFY(maxAbs(off) < 1e-15);
    QVERIFY(fusion.posterior.mean.rotationDistance(Pose::identity()) < 1e-12);
  }
  void yawFusionReducesToScalarFormulaInDegrees() {
    // yaw 10 deg (sigma 2 deg) and 16 deg (sigma 1 deg): (1 * 10 + 4 * 16) / 5 = 14.8 deg,
    // sigma^2 = 4 * 1 / 5 = 0.8 deg^2.
    const Vector6d s1 = vector6(0.1, 0.1, 0.1, degToRad(1), degToRad(1), degToRad(2));
    const Vector6d s2 = vector6(0.1, 0.1, 0.1, degToRad(1), degToRad(1), degToRad(1));
    const auto prior =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(0, 0, 0, 0, 0, degToRad(10)), s1);
    const auto measurement =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(0, 0, 0, 0, 0, degToRad(16)), s2);
    const PoseFusion fusion = fusePoses(prior, measurement);
    QVERIFY(std::abs(radToDeg(fusion.posterior.mean.toVector()[5]) - 14.8) < 1e-9);
    QVERIFY(std::abs(fusion.posterior.covariance(5, 5) - degToRad(1) * degToRad(1) * 0.8) < 1e-15);
    QVERIFY(std::abs(fusion.innovation[5] - degToRad(6)) < 1e-12);
  }
  void residualIsTakenInThePriorsFrame() {
    // The prior looks along +y (yaw 90 deg); a measurement 1 m further along world +y is 1 m
    // ahead in the prior's own frame, so the prior's x sigma (not its y sigma) weighs it.
    const Vector6d s1 = vector6(0.1, 1.0, 1.0, 0.01, 0.01, 0.01);
    const Vector6d s2 = vector6(0.1, 0.1, 0.1, 0.01, 0.01, 0.01);
    const auto prior =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(0, 0, 0, 0, 0, degToRad(90)), s1);
    const auto measurement =
        PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(0, 1, 0, 0, 0, degToRad(90)), s2);
    const PoseFusion fusion = fusePoses(prior, measurement);
    QVERIFY(fusion.innovation.head<3>().isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
    QVERIFY(fusion.posterior.mean.position.isApprox(Eigen::Vector3d(0, 0.5, 0), 1e-12));
  }
  void fusingAnEstimateWithItselfHalvesTheCovariance() {
    Matrix6d c = isotropicCovariance(0.05, degToRad(2));
    c(0, 5) = c(5, 0) = 0.3 * 0.05 * degToRad(2);  // correlated x and yaw
    PoseWithCovariance a;
    a.mean = Pose::fromXyzRpy(1, 2, 3, 0.1, -0.2, 0.3);
    a.covariance = c;
    const PoseFusion fusion = fusePoses(a, a);
    QVERIFY(fusion.posterior.mean.translationDistance(a.mean) < 1e-12);
    QVERIFY(fusion.posterior.mean.rotationDistance(a.mean) < 1e-12);
    QVERIFY(maxAbs(fusion.posterior.covariance - 0.5 * c) < 1e-15);
    QVERIFY(fusion.mahalanobis_squared < 1e-20);
  }
  void uninformativeMeasurementLeavesThePrior() {
    const auto prior = PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(1, 0, 0, 0, 0, 0.2),
                                                      Vector6d::Constant(0.01));
    const auto measurement = PoseWithCovariance::fromSigmas(Pose::fromXyzRpy(3, 1, 0, 0.1, 0, -0.4),
                                                            Vector6d::Constant(1e4));
    const PoseFusion fusion = fusePoses(prior, measurement);
    QVERIFY(fusion.posterior.mean.translationDistance(prior.mean) < 1e-8);
    QVERIFY(fusion.posterior.mean.rotationDistance(prior.mean) < 1e-8);
  }
  void singularCovariancesAreRejected() {
    const PoseWithCovariance exact;  // zero covariance
    QVERIFY_EXCEPTION_THROWN(fusePoses(exact, exact), InvalidArgument);
  }
  void retractUndoesLocalDifference() {
    const Pose a = Pose::fromXyzRpy(1, -2, 0.5, 0.3, -0.2, 2.5);
    const Pose b = Pose::fromXyzRpy(-0.5, 1, 2, -0.1, 0.4, -2.9);
    const Pose back = retract(a, localDifference(a, b));
    QVERIFY(back.translationDistance(b) < 1e-12);
    QVERIFY(back.rotationDistance(b) < 1e-12);
    const Vector6d delta = vector6(0.1, -0.2, 0.3, 0.05, -0.02, 0.4);
    QVERIFY(maxAbs(localDifference(a, retract(a, delta)) - delta) < 1e-12);
  }
  void rightJacobianInverseMatchesFiniteDifferences() {
    const Eigen::Vector3d phi(0.4, -0.7, 1.1);
    const Eigen::Matrix3d jinv = so3RightJacobianInverse(phi);
    const double h = 1e-6;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
      const Eigen::Vector3d numeric = (so3Log(so3Exp(phi) * so3Exp(e)) - phi) / h;
      QVERIFY((numeric - jinv.col(i)).norm() < 1e-5);
    }
  }
  void compositionJacobianCarriesPerturbationsThroughTheMotion() {
    const Pose previous = Pose::fromXyzRpy(1, 2, 0, 0.1, 0.05, 0.7);
    const Pose motion = Pose::fromXyzRpy(1.5, -0.3, 0.1, 0.02, -0.1, 0.5);
    const Matrix6d f = compositionJacobian(motion);
    const Pose nominal = previous.compose(motion);
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      const Vector6d d = h * Vector6d::Unit(i);
      const Vector6d numeric = localDifference(nominal, retract(previous, d).compose(motion)) / h;
      QVERIFY2((numeric - f.col(i)).norm() < 1e-5, qPrintable(QString::number(i)));
    }
  }
  void differenceJacobianMovesCovarianceBetweenTangents() {
    const Pose a = Pose::fromXyzRpy(0, 0, 0, 0.1, 0, 0.3);
    const Pose b = Pose::fromXyzRpy(1, 1, 0, 0.3, -0.2, 0.9);
    const Matrix6d hj = differenceJacobian(Pose::between(a, b));
    const Vector6d r0 = localDifference(a, b);
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      const Vector6d numeric = (localDifference(a, retract(b, h * Vector6d::Unit(i))) - r0) / h;
      QVERIFY2((numeric - hj.col(i)).norm() < 1e-5, qPrintable(QString::number(i)));
    }
  }
};

QTEST_APPLESS_MAIN(TestGaussianFusion)
#include "TestGaussianFusion.moc"
