#include <QtTest>

#include <cmath>
#include <random>
#include <vector>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/pose/OdometryModel.h"
#include "pvgrid/pose/PoseFilter.h"
#include "pvgrid/pose/PoseTangent.h"

using namespace pvgrid;

namespace {

/// Options without measurement floors, so the tests see R_k exactly as given.
FilterOptions testOptions() {
  FilterOptions options;
  options.measurement_floor_translation = 0.0;
  options.measurement_floor_rotation = 0.0;
  return options;
}

const Pose kForward = Pose::fromXyzRpy(0.5, 0.1, 0.02, 0.0, 0.0, degToRad(10));

PoseWithCovariance measurementAt(const Pose& pose, double sigma_t, double sigma_r) {
  PoseWithCovariance z;
  z.mean = pose;
  z.covariance = isotropicCovariance(sigma_t, sigma_r);
  return z;
}

Vector6d gaussianVector(std::mt19937& rng, const Vector6d& sigmas) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector6d v;
  for (int i = 0; i < 6; ++i)
    v[i] = sigmas[i] * normal(rng);
  return v;
}

/// Mean position error of each filter over a simulated trajectory: true motions are the
/// commanded ones with odometry noise of the model, measurements are the true poses with noise.
struct TrajectoryErrors {
  double rbf = 0.0;
  double brf = 0.0;
  double odometry = 0.0;
  double matching = 0.0;
};

TrajectoryErrors simulateTrajectory(unsigned seed) {
  const FilterOptions options = testOptions();
  const OdometryModel model(options);
  const double sigma_z_t = 0.03;
  const double sigma_z_r = degToRad(1.0);
  std::mt19937 rng(seed);
  auto rbf = makePoseFilter("rbf", options);
  auto brf = makePoseFilter("brf", options);
  auto odometry = makePoseFilter("odometry", options);
  auto matching = makePoseFilter("matching", options);
  Pose truth = options.initial_pose;
  Pose commanded = options.initial_pose;
  TrajectoryErrors errors;
  const int stops = 60;
  for (int k = 0; k < stops; ++k) {
    const Pose u = k == 0 ? Pose::identity() : kForward;
    // The simulator's odometry noise: added to the command's components (Simulator.cpp).
    truth = truth.compose(Pose::fromVector(u.toVector() + gaussianVector(rng, model.sigmas(u))));
    commanded = commanded.compose(u);
    const Vector6d noise = gaussianVector(rng, (Vector6d() << Eigen::Vector3d::Constant(sigma_z_t),
                                                Eigen::Vector3d::Constant(sigma_z_r))
                                                   .finished());
    const auto z = measurementAt(retract(truth, noise), sigma_z_t, sigma_z_r);
    errors.rbf += rbf->step(u, commanded, z).posterior.mean.translationDistance(truth);
    errors.brf += brf->step(u, commanded, z).posterior.mean.translationDistance(truth);
    errors.odometry += odometry->step(u, commanded, z).posterior.mean.translationDistance(truth);
    errors.matching += matching->step(u, commanded, z).posterior.mean.translationDistance(truth);
  }
  errors.rbf /= stops;
  errors.brf /= stops;
  errors.odometry /= stops;
  errors.matching /= stops;
  return errors;
}

}  // namespace

class TestPoseFilters : public QObject {
  Q_OBJECT
 private slots:
  void factoryMakesEveryNamedFilter() {
    for (const std::string& name : poseFilterNames()) {
      QCOMPARE(QString::fromStdString(makePoseFilter(name)->name()), QString::fromStdString(name));
    }
  }
  void factoryRejectsUnknownNames() {
    QVERIFY_EXCEPTION_THROWN(makePoseFilter("kalman"), InvalidArgument);
  }
  void odometrySigmaGrowsWithTheMotionAboveTheFloor() {
    FilterOptions options;
    options.odometry_epsilon = 0.1;
    const OdometryModel model(options);
    const Vector6d s = model.sigmas(Pose::fromXyzRpy(2.0, 0.0, 0.0, 0.0, 0.0, degToRad(30)));
    QVERIFY(std::abs(s[0] - 0.2) < 1e-12);
    QCOMPARE(s[1], options.odometry_floor_translation);
    QCOMPARE(s[3], options.odometry_floor_rotation);
    QVERIFY(std::abs(s[5] - 0.1 * degToRad(30)) < 1e-12);
    const Matrix6d q = model.covariance(Pose::identity());
    QCOMPARE(q(0, 0), options.odometry_floor_translation * options.odometry_floor_translation);
  }
  void odometryCovarianceIsTheCommandNoiseSeenFromThePoseReached() {
    // Noise added to the components (x, y, z, roll, pitch, yaw) of U, as the simulator adds it,
    // appears in the tangent of the pose reached as G n; Q must be G diag(sigma^2) G^T. G by
    // central differences of localDifference(U, U(v + h e_i)).
    FilterOptions options;
    options.odometry_epsilon = 0.04;
    const OdometryModel model(options);
    const Pose u = Pose::fromXyzRpy(0.7, 0.1, 0.0, degToRad(2.0), degToRad(-3.0), degToRad(25.0));
    const Vector6d v = u.toVector();
    Matrix6d g;
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      Vector6d dv = Vector6d::Zero();
      dv[i] = h;
      g.col(i) = (localDifference(u, Pose::fromVector(v + dv)) -
                  localDifference(u, Pose::fromVector(v - dv))) /
                 (2.0 * h);
    }
    const Vector6d s = model.sigmas(u);
    const Matrix6d want = g * s.cwiseProduct(s).asDiagonal() * g.transpose();
    const Matrix6d q = model.covariance(u);
    QVERIFY2((q - want).cwiseAbs().maxCoeff() < 1e-9 * want.cwiseAbs().maxCoeff(),
             qPrintable(QString::number((q - want).cwiseAbs().maxCoeff())));
    // A pure 25 degree turn moves sin(25 deg) of the forward sigma (0.028 m) into y.
    const Matrix6d turn =
        model.covariance(Pose::fromXyzRpy(0.7, 0.1, 0.0, 0.0, 0.0, degToRad(25.0)));
    const double forward = 0.04 * 0.7;
    const double lateral = std::max(0.04 * 0.1, options.odometry_floor_translation);
    const double sy2 = std::pow(std::sin(degToRad(25.0)) * forward, 2) +
                       std::pow(std::cos(degToRad(25.0)) * lateral, 2);
    QVERIFY(std::abs(turn(1, 1) - sy2) < 1e-12);
  }
  void predictionRotatesThePreviousCovarianceIntoTheNewFrame() {
    // A pure 90 degree turn in place: the old x uncertainty becomes the new y uncertainty.
    FilterOptions options = testOptions();
    options.odometry_epsilon = 0.0;
    options.odometry_floor_translation = 0.0;
    options.odometry_floor_rotation = 0.0;
    const OdometryModel model(options);
    PoseWithCovariance previous;
    previous.covariance.diagonal() << 0.04, 0.0, 0.0, 0.0, 0.0, 0.0;
    const auto prior = model.predict(previous, Pose::fromXyzRpy(0, 0, 0, 0, 0, degToRad(90)));
    QVERIFY(std::abs(prior.covariance(1, 1) - 0.04) < 1e-15);
    QVERIFY(std::abs(prior.covariance(0, 0)) < 1e-15);
  }
  void headingUncertaintyBecomesLateralUncertaintyAfterDriving() {
    FilterOptions options = testOptions();
    options.odometry_epsilon = 0.0;
    options.odometry_floor_translation = 0.0;
    options.odometry_floor_rotation = 0.0;
    const OdometryModel model(options);
    PoseWithCovariance previous;
    previous.covariance(5, 5) = 0.01;  // yaw sigma 0.1 rad
    const auto prior = model.predict(previous, Pose::fromXyzRpy(2, 0, 0, 0, 0, 0));
    // 2 m ahead with sigma_yaw 0.1 rad: sigma_y = 0.2 m, correlated with yaw.
    QVERIFY(std::abs(prior.covariance(1, 1) - 0.04) < 1e-12);
    QVERIFY(std::abs(prior.covariance(1, 5) - 0.02) < 1e-12);
  }
  void rbfPosteriorBecomesTheNextPrior() {
    const FilterOptions options = testOptions();
    auto rbf = makePoseFilter("rbf", options);
    const OdometryModel model(options);
    const auto z = measurementAt(Pose::fromXyzRpy(0.55, 0.1, 0, 0, 0, degToRad(9)), 0.02, 0.01);
    const FilterStep first = rbf->step(kForward, kForward, z);
    QVERIFY(first.measurement_used);
    const FilterStep second = rbf->step(kForward, kForward.compose(kForward), std::nullopt);
    const PoseWithCovariance expected = model.predict(first.posterior, kForward);
    QVERIFY(second.prior.mean.translationDistance(expected.mean) < 1e-12);
    QVERIFY((second.prior.covariance - expected.covariance).cwiseAbs().maxCoeff() < 1e-15);
    QVERIFY(!second.measurement_used);
  }
  void rbfCovarianceShrinksWithGoodMeasurementsAndGrowsWithOdometryOnly() {
    const FilterOptions options = testOptions();
    auto rbf = makePoseFilter("rbf", options);
    Pose commanded;
    double previous_trace = 0.0;
    for (int k = 0; k < 10; ++k) {
      commanded = commanded.compose(kForward);
      const FilterStep s = rbf->step(kForward, commanded, std::nullopt);
      const double trace = s.posterior.covariance.trace();
      QVERIFY2(trace > previous_trace, "odometry alone must grow the covariance");
      previous_trace = trace;
    }
    for (int k = 0; k < 10; ++k) {
      commanded = commanded.compose(kForward);
      const FilterStep s =
          rbf->step(kForward, commanded, measurementAt(commanded, 0.01, degToRad(0.2)));
      QVERIFY(s.posterior.covariance.trace() < s.prior.covariance.trace());
      QVERIFY(s.posterior.covariance.trace() < previous_trace);
    }
    // Settled: every posterior sigma below the measurement's own.
    const FilterStep last = rbf->step(kForward, commanded.compose(kForward),
                                      measurementAt(commanded.compose(kForward), 0.01, 0.0035));
    QVERIFY(last.posterior.sigmas().head<3>().maxCoeff() < 0.01);
  }
  void brfForgetsEverythingBetweenStops() {
    const FilterOptions options = testOptions();
    auto a = makePoseFilter("brf", options);
    auto b = makePoseFilter("brf", options);
    // a sees a wild measurement at the first stop, b sees none.
    a->step(kForward, kForward, measurementAt(Pose::fromXyzRpy(5, 5, 0, 0, 0, 1), 0.01, 0.01));
    b->step(kForward, kForward, std::nullopt);
    const Pose commanded = kForward.compose(kForward);
    const auto z = measurementAt(Pose::fromXyzRpy(1.0, 0.3, 0, 0, 0, 0.3), 0.05, 0.02);
    const FilterStep sa = a->step(kForward, commanded, z);
    const FilterStep sb = b->step(kForward, commanded, z);
    QVERIFY(sa.posterior.mean.translationDistance(sb.posterior.mean) < 1e-15);
    QVERIFY(sa.prior.mean.translationDistance(commanded) < 1e-15);
    QVERIFY((sa.prior.covariance -
             isotropicCovariance(options.brf_sigma_translation, options.brf_sigma_rotation))
                .cwiseAbs()
                .maxCoeff() == 0.0);
  }
  void odometryIgnoresMeasurements() {
    auto odometry = makePoseFilter("odometry", testOptions());
    const FilterStep s = odometry->step(
        kForward, kForward, measurementAt(Pose::fromXyzRpy(3, 0, 0, 0, 0, 0), 0.001, 0.001));
    QVERIFY(!s.measurement_used);
    QVERIFY(s.posterior.mean.translationDistance(kForward) < 1e-12);
  }
  void matchingTakesTheMeasurementAndFallsBackToThePrior() {
    auto matching = makePoseFilter("matching", testOptions());
    const Pose z_pose = Pose::fromXyzRpy(0.7, 0.0, 0, 0, 0, 0);
    const FilterStep s1 = matching->step(kForward, kForward, measurementAt(z_pose, 0.01, 0.01));
    QVERIFY(s1.measurement_used);
    QVERIFY(s1.posterior.mean.translationDistance(z_pose) < 1e-15);
    const FilterStep s2 = matching->step(kForward, kForward.compose(kForward), std::nullopt);
    QVERIFY(!s2.measurement_used);
    QVERIFY(s2.posterior.mean.translationDistance(z_pose.compose(kForward)) < 1e-12);
  }
  void gateRejectsMeasurementsFarFromThePrior() {
    FilterOptions options = testOptions();
    options.measurement_gate = 22.46;
    auto rbf = makePoseFilter("rbf", options);
    const FilterStep s = rbf->step(kForward, kForward,
                                   measurementAt(Pose::fromXyzRpy(4, 0, 0, 0, 0, 0), 0.01, 0.01));
    QVERIFY(!s.measurement_used);
    QVERIFY(s.posterior.mean.translationDistance(kForward) < 1e-12);
  }
  void rbfBeatsBrfAndOdometryOnASimulatedTrajectory() {
    double rbf = 0.0, brf = 0.0, odometry = 0.0, matching = 0.0;
    const int runs = 5;
    for (int run = 0; run < runs; ++run) {
      const TrajectoryErrors e = simulateTrajectory(1234u + run);
      QVERIFY2(e.rbf < e.brf, "rbf must beat brf on every run");
      QVERIFY2(e.rbf < e.odometry, "rbf must beat odometry on every run");
      rbf += e.rbf / runs;
      brf += e.brf / runs;
      odometry += e.odometry / runs;
      matching += e.matching / runs;
    }
    qInfo(
        "mean position error over %d runs x 60 stops: rbf %.4f m, brf %.4f m, matching %.4f m, "
        "odometry %.4f m",
        runs, rbf, brf, matching, odometry);
    QVERIFY(rbf < matching);
    QVERIFY(brf < odometry);
  }
};

QTEST_APPLESS_MAIN(TestPoseFilters)
#include "TestPoseFilters.moc"
