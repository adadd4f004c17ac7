#include <QtTest>

#include <chrono>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include "../../../core/src/registration/IterationCycle.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/ThreeDtk.h"
#include "pvgrid/registration/ScanMatcher.h"

using namespace pvgrid;

namespace {

/// An axis-aligned rectangle of a surface: `corner` plus s * `u` + t * `v`, s, t in [0, 1].
struct Patch {
  Eigen::Vector3d corner;
  Eigen::Vector3d u;
  Eigen::Vector3d v;
};

void addBox(std::vector<Patch>& patches, const Eigen::Vector3d& lo, const Eigen::Vector3d& size) {
  const Eigen::Vector3d x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
  patches.push_back({lo, x, y});
  patches.push_back({lo + z, x, y});
  patches.push_back({lo, x, z});
  patches.push_back({lo + y, x, z});
  patches.push_back({lo, y, z});
  patches.push_back({lo + x, y, z});
}

/// A room of 8 x 6 x 3 m (floor, ceiling, four walls) with three boxes on the floor.
std::vector<Patch> roomPatches() {
  std::vector<Patch> patches;
  addBox(patches, Eigen::Vector3d(-4, -3, 0), Eigen::Vector3d(8, 6, 3));
  addBox(patches, Eigen::Vector3d(1.0, 0.5, 0), Eigen::Vector3d(0.6, 0.4, 0.5));
  addBox(patches, Eigen::Vector3d(-2.0, -1.5, 0), Eigen::Vector3d(0.5, 0.8, 0.9));
  addBox(patches, Eigen::Vector3d(-0.5, 1.8, 0), Eigen::Vector3d(1.2, 0.5, 0.4));
  return patches;
}

/// A corridor 20 m long along x, 2 m wide, 2.5 m high, open at both ends, one small box.
std::vector<Patch> corridorPatches() {
  std::vector<Patch> patches;
  const Eigen::Vector3d x(20, 0, 0), y(0, 2, 0), z(0, 0, 2.5);
  const Eigen::Vector3d lo(-10, -1, 0);
  patches.push_back({lo, x, y});
  patches.push_back({lo + z, x, y});
  patches.push_back({lo, x, z});
  patches.push_back({lo + y, x, z});
  addBox(patches, Eigen::Vector3d(0.0, 0.6, 0), Eigen::Vector3d(0.2, 0.2, 0.2));
  return patches;
}

/// Points sampled uniformly on the patches (about `density` per m^2), moved by `pose`, with
/// Gaussian noise `sigma` along each axis.
Cloud sampleSurfaces(const std::vector<Patch>& patches, double density, unsigned seed,
                     const Pose& pose = Pose::identity(), double sigma = 0.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  Cloud cloud;
  for (const Patch& patch : patches) {
    const double area = patch.u.cross(patch.v).norm();
    const int n = static_cast<int>(area * density);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector3d p = patch.corner + unit(rng) * patch.u + unit(rng) * patch.v;
      if (sigma > 0.0)
        p += sigma * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      cloud.add(pose.transformPoint(p).cast<float>(), Eigen::Vector3f::Zero(), BeamKind::Hit);
    }
  }
  return cloud;
}

/// The known transform (source into target) of the synthetic tests.
const Pose kTruth = Pose::fromXyzRpy(0.30, -0.20, 0.05, degToRad(2.0), degToRad(-1.5), degToRad(8));

/// target: the room; source: an independent sample of the room seen from kTruth
/// (p_source = kTruth^-1 p_room), so matchClouds must return kTruth.
void roomPair(Cloud& source, Cloud& target) {
  target = sampleSurfaces(roomPatches(), 400.0, 1);
  source = sampleSurfaces(roomPatches(), 400.0, 2, kTruth.inverse());
}

ScanMatcherOptions roomOptions(MatchMethod method) {
  ScanMatcherOptions options;
  options.method = method;
  options.voxel_leaf_size = 0.1;
  options.max_correspondence_distance = 1.0;
  options.max_iterations = 100;
  return options;
}

void checkRecovered(const MatchResult& r, const Pose& expected, double metres, double degrees) {
  const double dt = r.transform.translationDistance(expected);
  const double dr = radToDeg(r.transform.rotationDistance(expected));
  qInfo("error %.3f mm, %.4f deg, %d iterations, fitness %.2e m^2, inliers %.3f", dt * 1e3, dr,
        r.iterations, r.fitness, r.inlier_share);
  QVERIFY2(r.converged, r.reason.c_str());
  QVERIFY2(r.accepted, r.reason.c_str());
  QVERIFY2(dt < metres, "translation error too large");
  QVERIFY2(dr < degrees, "rotation error too large");
}

bool positiveDefinite(const Matrix6d& c) {
  return (c - c.transpose()).cwiseAbs().maxCoeff() < 1e-12 * c.cwiseAbs().maxCoeff() &&
         Eigen::SelfAdjointEigenSolver<Matrix6d>(c).eigenvalues().minCoeff() > 0.0;
}

}  // namespace

class TestScanMatcher : public QObject {
  Q_OBJECT
 private slots:
  void methodNamesRoundTrip() {
    for (MatchMethod m : {MatchMethod::Gicp, MatchMethod::PointToPlane, MatchMethod::PointToPoint})
      QVERIFY(parseMatchMethod(matchMethodName(m)) == m);
    QVERIFY_EXCEPTION_THROWN(parseMatchMethod("ndt"), InvalidArgument);
  }
  void gicpRecoversAKnownTransformOfARoom() {
    Cloud source, target;
    roomPair(source, target);
    const MatchResult r =
        matchClouds(source, target, Pose::identity(), roomOptions(MatchMethod::Gicp));
    checkRecovered(r, kTruth, 0.001, 0.05);
  }
  void pointToPlaneRecoversAKnownTransformOfARoom() {
    Cloud source, target;
    roomPair(source, target);
    const MatchResult r =
        matchClouds(source, target, Pose::identity(), roomOptions(MatchMethod::PointToPlane));
    checkRecovered(r, kTruth, 0.001, 0.05);
  }
  void pointToPointGetsCloseOnARoom() {
    // Point-to-point pairs independent samples, so it is only centimetre-accurate here.
    Cloud source, target;
    roomPair(source, target);
    const MatchResult r =
        matchClouds(source, target, Pose::identity(), roomOptions(MatchMethod::PointToPoint));
    QVERIFY(r.transform.translationDistance(kTruth) < 0.05);
    QVERIFY(radToDeg(r.transform.rotationDistance(kTruth)) < 1.0);
  }
  void onlyHitPointsAreMatched() {
    Cloud source, target;
    roomPair(source, target);
    for (int i = 0; i < 2000; ++i) {  // far-away no-return beams must not matter
      source.add(Eigen::Vector3f(30.0f, 0.01f * i, 0.0f), Eigen::Vector3f::Zero(),
                 BeamKind::NoReturn);
    }
    const MatchResult r =
        matchClouds(source, target, Pose::identity(), roomOptions(MatchMethod::Gicp));
    checkRecovered(r, kTruth, 0.001, 0.05);
  }
  void iterationsAreKeptForReplay() {
    Cloud source, target;
    roomPair(source, target);
    ScanMatcherOptions options = roomOptions(MatchMethod::PointToPlane);
    options.keep_iterations = true;
    const MatchResult r = matchClouds(source, target, Pose::identity(), options);
    QCOMPARE(static_cast<int>(r.iteration_transforms.size()), r.iterations);
    QVERIFY(r.iterations > 1);
    QVERIFY(r.iteration_transforms.back().translationDistance(r.transform) < 1e-4);
    QVERIFY(r.iteration_transforms.front().translationDistance(Pose::identity()) > 1e-3);
  }
  void farInitialGuessIsReportedAsNotAccepted() {
    Cloud source, target;
    roomPair(source, target);
    ScanMatcherOptions options = roomOptions(MatchMethod::Gicp);
    options.max_correspondence_distance = 0.3;
    const Pose far = Pose::fromXyzRpy(6.0, 4.0, 1.0, 0.0, 0.0, degToRad(135));
    const MatchResult r = matchClouds(source, target, far, options);
    qInfo("far guess: converged %d, fitness %.3g, inliers %.3f: %s", r.converged, r.fitness,
          r.inlier_share, r.reason.c_str());
    QVERIFY(!r.accepted);
    QVERIFY(!r.reason.empty());
  }
  void covarianceIsPositiveDefiniteAndSmallForAWellConstrainedRoom() {
    Cloud source, target;
    roomPair(source, target);
    // Noise of 5 mm gives a residual variance, so the Hessian covariance is not zero.
    source = sampleSurfaces(roomPatches(), 400.0, 2, kTruth.inverse(), 0.005);
    const MatchResult r =
        matchClouds(source, target, Pose::identity(), roomOptions(MatchMethod::PointToPlane));
    QVERIFY(positiveDefinite(r.covariance));
    const Vector6d sigma = r.covariance.diagonal().cwiseSqrt();
    QVERIFY(sigma.head<3>().maxCoeff() < 0.001);
    QVERIFY(sigma.tail<3>().maxCoeff() < degToRad(0.05));
  }
  void covarianceIsLargestAlongAPoorlyConstrainedCorridor() {
    const Pose motion = Pose::fromXyzRpy(0.05, 0.02, 0.0, 0.0, 0.0, degToRad(1.0));
    const Cloud target = sampleSurfaces(corridorPatches(), 300.0, 3, Pose::identity(), 0.005);
    const Cloud source = sampleSurfaces(corridorPatches(), 300.0, 4, motion.inverse(), 0.005);
    ScanMatcherOptions options = roomOptions(MatchMethod::Gicp);
    options.max_correspondence_distance = 0.3;
    const MatchResult r = matchClouds(source, target, Pose::identity(), options);
    QVERIFY(positiveDefinite(r.covariance));
    const Vector6d sigma = r.covariance.diagonal().cwiseSqrt();
    qInfo("corridor sigmas: x %.2e, y %.2e, z %.2e m", sigma[0], sigma[1], sigma[2]);
    QVERIFY(sigma[0] > 5.0 * sigma[1]);
    QVERIFY(sigma[0] > 5.0 * sigma[2]);
  }
  void iterationThatReturnsToAnEarlierTransformHasConverged() {
    using detail::IterationCycle;
    const auto shifted = [](double x, double yaw = 0.0) {
      Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
      t.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
      t(0, 3) = x;
      return t;
    };
    // Epsilons 10 um / 1e-5 rad; a cycle may span 0.5 mm / 1e-3 rad (1 % of a 5 cm leaf).
    const auto cycle = [&] { return IterationCycle(shifted(0.0), 1e-5, 1e-5, 5e-4, 1e-3); };
    {
      // Two transforms 33 um apart, back and forth (the 3DTK scans' stop 1): found at the
      // first return.
      IterationCycle c = cycle();
      QVERIFY(!c.add(shifted(33e-6)));
      QVERIFY(c.add(shifted(1e-6)));
    }
    {
      // A cycle of three, with a small turn.
      IterationCycle c = cycle();
      QVERIFY(!c.add(shifted(40e-6, 2e-5)));
      QVERIFY(!c.add(shifted(-30e-6, -1e-5)));
      QVERIFY(c.add(shifted(2e-6)));
    }
    {
      // Back and forth between poses 2 cm apart: no convergence.
      IterationCycle c = cycle();
      for (int i = 1; i <= 10; ++i)
        QVERIFY(!c.add(shifted(i % 2 ? 0.02 : 0.0)));
    }
    {
      // Back and forth between two headings 2e-3 rad apart (beyond the 1e-3 rad spread), the
      // positions within the spread: no convergence.
      IterationCycle c = cycle();
      for (int i = 1; i <= 10; ++i)
        QVERIFY(!c.add(shifted(i % 2 ? 1e-5 : 0.0, i % 2 ? 2e-3 : 0.0)));
    }
    {
      // Steady progress in one direction, however small the steps, never cycles.
      IterationCycle c = cycle();
      double x = 0.0;
      for (int i = 1; i <= 20; ++i) {
        x += 2e-5;
        QVERIFY(!c.add(shifted(x)));
      }
    }
    {
      // A return after more than IterationCycle::kMaxLength iterations is not looked for.
      IterationCycle c = cycle();
      for (int i = 1; i <= IterationCycle::kMaxLength; ++i)
        QVERIFY(!c.add(shifted(i * 1e-4)));
      QVERIFY(!c.add(shifted(0.0)));
    }
  }

  void tooFewPointsAreAnError() {
    Cloud tiny;
    tiny.add(Eigen::Vector3f(1, 0, 0), Eigen::Vector3f::Zero(), BeamKind::Hit);
    Cloud source, target;
    roomPair(source, target);
    QVERIFY_EXCEPTION_THROWN(matchClouds(tiny, target, Pose::identity()), InvalidArgument);
  }
  void realScan001MatchesScan000LikeThe3dtkReference_data() {
    QTest::addColumn<int>("method");
    QTest::newRow("gicp") << static_cast<int>(MatchMethod::Gicp);
    QTest::newRow("point-to-plane") << static_cast<int>(MatchMethod::PointToPlane);
  }
  void realScan001MatchesScan000LikeThe3dtkReference() {
    QFETCH(int, method);
    const std::string folder = test::realDataPath("3dtk-nodding-laser");
    if (folder.empty())
      QSKIP("../shared/realdata is not available");
    const SensorModel sensor = threeDtkSensor();
    const Cloud scan0 = readThreeDtkScan(folder + "/scan000.3d", sensor);
    const Cloud scan1 = readThreeDtkScan(folder + "/scan001.3d", sensor);
    const Pose odometry = Pose::between(readThreeDtkPose(folder + "/scan000.pose"),
                                        readThreeDtkPose(folder + "/scan001.pose"));
    const Pose reference = Pose::between(readThreeDtkFrames(folder + "/scan000.frames"),
                                         readThreeDtkFrames(folder + "/scan001.frames"));
    ScanMatcherOptions options;
    options.method = static_cast<MatchMethod>(method);
    // Coarser leaves weigh the sparse far field more and pull x, z and pitch (a weakly
    // constrained combination in this corridor) away from slam6D's result: 5.7 cm, 1.4 deg
    // at 0.1 m, 1.4-3 cm, 0.3-0.8 deg at 0.02 m (measured).
    options.voxel_leaf_size = 0.02;
    options.max_correspondence_distance = 0.5;
    const auto start = std::chrono::steady_clock::now();
    const MatchResult r = matchClouds(scan1, scan0, odometry, options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double dt = r.transform.translationDistance(reference);
    const double dr = radToDeg(r.transform.rotationDistance(reference));
    qInfo(
        "scan001 -> scan000: %.1f s, %zu/%zu points, %d iterations, fitness %.2e m^2, inliers "
        "%.3f; vs .frames %.1f mm, %.3f deg; odometry vs .frames %.1f mm, %.3f deg",
        seconds, r.source_points, r.target_points, r.iterations, r.fitness, r.inlier_share,
        dt * 1e3, dr, odometry.translationDistance(reference) * 1e3,
        radToDeg(odometry.rotationDistance(reference)));
    QVERIFY2(r.accepted, r.reason.c_str());
    QVERIFY(dt < 0.05);
    QVERIFY(dr < 1.5);
    QVERIFY(positiveDefinite(r.covariance));
  }
};

QTEST_APPLESS_MAIN(TestScanMatcher)
#include "TestScanMatcher.moc"
