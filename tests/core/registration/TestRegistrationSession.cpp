// The registration session on the simulated sample data: the targets of docs/registration.md
// (F1 of the rbf map, pose errors of rbf against brf), the records, the history, rerun and
// cancellation.

#include <QtTest>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "../../../core/src/registration/SessionFilter.h"
#include "SessionTestMain.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/pose/PoseFilter.h"
#include "pvgrid/registration/RegistrationSession.h"

using namespace pvgrid;

namespace {

std::shared_ptr<const Dataset> sampleData() {
  static const std::shared_ptr<const Dataset> dataset =
      std::make_shared<Dataset>(loadDataset(test::sourcePath("sample_data/box-room")));
  return dataset;
}

/// The session options of the sample-data tests: the defaults, with the simulator's own
/// odometry model (sample_data/README.md: epsilon 0.04 per component of U_k, at least 1e-4 m or
/// 1e-4 rad) and measurement floors calibrated on this data (docs/registration.md): the matches
/// are off by 0.34 mm / 0.004 deg RMS per axis where the matcher's Hessian covariance says
/// 0.2 mm / 0.004 deg, so 0.3 mm / 0.002 deg added in quadrature make the normalised errors
/// about 1. Both filters then weigh each source as it deserves. brf ignores the odometry model
/// by design (its prior is fixed around the commanded pose).
RegistrationOptions sampleOptions(const std::string& filter) {
  RegistrationOptions options;
  options.filter = filter;
  options.filter_options.odometry_epsilon = 0.04;
  options.filter_options.odometry_floor_translation = 1e-4;
  options.filter_options.odometry_floor_rotation = 1e-4;
  options.filter_options.measurement_floor_translation = 0.0003;
  options.filter_options.measurement_floor_rotation = degToRad(0.002);
  return options;
}

/// One finished session per filter, shared by the tests (each full run takes seconds).
const RegistrationSession& finishedSession(const std::string& filter) {
  static std::map<std::string, std::unique_ptr<RegistrationSession>> sessions;
  auto& s = sessions[filter];
  if (!s) {
    s = std::make_unique<RegistrationSession>(sampleData(), sampleOptions(filter));
    s->runAll();
  }
  return *s;
}

struct MeanError {
  double translation_m = 0.0;
  double rotation_deg = 0.0;
};

MeanError meanPoseError(const RegistrationSession& s) {
  MeanError e;
  for (const StepRecord& r : s.records()) {
    e.translation_m += r.pose_error->translation_m / s.completedSteps();
    e.rotation_deg += r.pose_error->rotation_deg / s.completedSteps();
  }
  return e;
}

/// True when both grids hold the same observed cells with the same log-odds.
bool sameCells(const VoxelGrid& a, const VoxelGrid& b) {
  if (a.counts().observed() != b.counts().observed())
    return false;
  bool same = true;
  a.forEachCell([&](const VoxelKey& key, float l) {
    const CellView v = b.cell(key);
    if (!v.observed || v.log_odds != l)
      same = false;
  });
  return same;
}

/// Cancels once `after` updates have been reported.
class CancelAfter : public Progress {
 public:
  explicit CancelAfter(int after) : after_(after) {}
  void update(double, std::string_view) override { ++updates_; }
  bool isCancelled() const override { return updates_ >= after_; }

 private:
  int after_;
  int updates_ = 0;
};

}  // namespace

class TestRegistrationSession : public QObject {
  Q_OBJECT
 private slots:
  void filterStepsEqualThePoseFilterClasses() {
    FilterOptions o;
    o.measurement_gate = 30.0;
    for (const std::string& name : poseFilterNames()) {
      auto filter = makePoseFilter(name, o);
      PoseWithCovariance previous = initialEstimate(o);
      Pose commanded;
      for (int k = 0; k < 6; ++k) {
        const Pose u = Pose::fromXyzRpy(0.6, 0.05 * k, 0.0, 0.0, 0.0, degToRad(3.0 * k));
        commanded = commanded.compose(u);
        std::optional<PoseWithCovariance> z;
        if (k % 3 != 2) {
          z = PoseWithCovariance::fromSigmas(
              commanded.compose(Pose::fromXyzRpy(0.01 * k, -0.02, 0.0, 0.0, 0.0, 0.01)),
              Vector6d::Constant(0.002));
        }
        const FilterStep want = filter->step(u, commanded, z);
        const FilterStep got = detail::filterStep(name, o, previous, u, commanded, z);
        QVERIFY(got.posterior.mean.position.isApprox(want.posterior.mean.position, 1e-12));
        QVERIFY(got.posterior.covariance.isApprox(want.posterior.covariance, 1e-12));
        QVERIFY(got.prior.covariance.isApprox(want.prior.covariance, 1e-12));
        QCOMPARE(got.measurement_used, want.measurement_used);
        previous = got.posterior;
      }
    }
  }

  void rbfMapOfTheSampleDataReachesF1OfNinetyFivePercent() {
    const RegistrationSession& s = finishedSession("rbf");
    QVERIFY(s.finished());
    const StepRecord& last = s.record(s.stepCount() - 1);
    QVERIFY(last.accuracy.has_value());
    qInfo("rbf final: F1 %.4f, precision %.4f, recall %.4f, IoU %.4f, %zu occupied cells",
          last.accuracy->f1, last.accuracy->precision, last.accuracy->recall, last.accuracy->iou,
          last.cells.occupied);
    QVERIFY2(last.accuracy->f1 >= 0.95, qPrintable(QString::number(last.accuracy->f1)));
  }

  void rbfPoseErrorIsBelowBrfAndBelowTwoCentimetresAndHalfADegree() {
    const MeanError rbf = meanPoseError(finishedSession("rbf"));
    const MeanError brf = meanPoseError(finishedSession("brf"));
    const MeanError odo = meanPoseError(finishedSession("odometry"));
    qInfo(
        "mean pose error: rbf %.2f mm / %.3f deg, brf %.2f mm / %.3f deg, odometry %.2f mm / "
        "%.3f deg",
        rbf.translation_m * 1e3, rbf.rotation_deg, brf.translation_m * 1e3, brf.rotation_deg,
        odo.translation_m * 1e3, odo.rotation_deg);
    // rbf gains where the odometry is better than the match (z, roll, pitch: the simulator's
    // noise there is 0.1 mm / 0.006 deg per stop). In x, y and yaw the match is 10-100 times
    // better than the odometry, so both filters follow the match there and the translation
    // margin is small: rbf 0.46 mm against brf 0.49 mm (18 December 2026; before the matcher
    // took cycling correspondences as converged, 0.46-0.47 against 0.46-0.48 mm, the order
    // flipping with small matcher changes; docs/registration.md).
    QVERIFY2(rbf.translation_m < brf.translation_m, qPrintable(QString("rbf %1 mm, brf %2 mm")
                                                                   .arg(rbf.translation_m * 1e3)
                                                                   .arg(brf.translation_m * 1e3)));
    QVERIFY(rbf.rotation_deg < brf.rotation_deg);
    QVERIFY(rbf.translation_m < 0.02);
    QVERIFY(rbf.rotation_deg < 0.5);
    QVERIFY(rbf.translation_m < odo.translation_m);
  }

  void recordsHoldEveryPartOfTheStep() {
    const RegistrationSession& s = finishedSession("rbf");
    QCOMPARE(s.completedSteps(), 8);
    const StepRecord& first = s.record(0);
    QVERIFY(!first.match.attempted);  // nothing to match stop 0 against
    QVERIFY(!first.measurement_used);
    for (int k = 1; k < s.completedSteps(); ++k) {
      const StepRecord& r = s.record(k);
      QCOMPARE(r.stop, k);
      QCOMPARE(r.filter, std::string("rbf"));
      QVERIFY2(r.match.accepted, r.match.reason.c_str());
      QVERIFY(r.measurement.has_value());
      QVERIFY(r.measurement_used);
      QVERIFY(r.match.fitness > 0.0 && r.match.fitness < 0.01);
      QVERIFY(r.match.inlier_share > 0.5);
      QCOMPARE(r.match.stages, 3);
      QVERIFY(r.match.iterations >= 3);
      QCOMPARE(static_cast<int>(r.match.iteration_poses.size()), r.match.iterations);
      // The measurement covariance comes from the matcher (not a constant) and is tighter than
      // the prior; the posterior is tighter than both.
      const double prior_x = r.prior.covariance(0, 0);
      const double post_x = r.posterior.covariance(0, 0);
      QVERIFY(r.measurement->covariance(0, 0) > 0.0);
      QVERIFY(r.measurement->covariance(0, 0) < 1e-4);
      QVERIFY(post_x < prior_x);
      QVERIFY(r.timings.conversion_ms > 0.0);
      QVERIFY(r.timings.matching_ms > 0.0);
      QVERIFY(r.timings.integration_ms > 0.0);
      QVERIFY(r.timings.gradient_ms > 0.0);
      QVERIFY(r.timings.target_ms > 0.0);
      QVERIFY(std::abs(r.timings.step_ms - (r.timings.conversion_ms + r.timings.matching_ms +
                                            r.timings.fusion_ms + r.timings.integration_ms +
                                            r.timings.gradient_ms + r.timings.target_ms)) < 1e-9);
      QVERIFY(r.points > 150000);
      QCOMPARE(r.total_points, s.record(k - 1).total_points + r.points);
      QVERIFY(r.cells.occupied > s.record(k - 1).cells.occupied / 2);
      QVERIFY(r.compression.log10_ratio > s.record(k - 1).compression.log10_ratio);
      QVERIFY(r.accuracy.has_value());
      QVERIFY(r.pose_error.has_value());
      QVERIFY(r.map_sigma_pose > 0.0 && r.map_sigma_pose < 0.02);
    }
  }

  void historyGivesBackTheMapAfterEveryStepQuickly() {
    RegistrationOptions options;
    options.evaluate_accuracy = false;
    options.compute_gradient = false;
    RegistrationSession s(sampleData(), options);
    std::vector<std::size_t> observed;
    std::vector<std::pair<VoxelKey, float>> after_two;
    const auto run_start = std::chrono::steady_clock::now();
    for (int k = 0; k < 4; ++k) {
      s.runTo(k);
      observed.push_back(s.currentMap().counts().observed());
      if (k == 2)
        s.currentMap().forEachCell([&](const VoxelKey& key, float l) {
          after_two.push_back({key, l});
        });
    }
    const double run_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - run_start)
            .count();
    const VoxelGrid map2 = s.mapAfter(2);
    QCOMPARE(map2.counts().observed(), after_two.size());
    for (const auto& [key, l] : after_two)
      QCOMPARE(map2.cell(key).log_odds, l);
    QVERIFY(sameCells(s.mapAfter(3), s.currentMap()));
    QCOMPARE(s.mapAfter(-1).counts().observed(), std::size_t(0));
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 4; ++k) {
      const VoxelGrid map = s.mapAfter(k);
      QCOMPARE(map.counts().observed(), observed[k]);
      QCOMPARE(map.sweepCount(), k + 1);
    }
    const double restore_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    qInfo("4 steps: %.0f ms to compute, %.0f ms to restore all 4 maps from the history (%.1f MB)",
          run_ms, restore_ms, s.history().memoryBytes() / 1e6);
    QVERIFY(restore_ms < run_ms / 5.0);
    QVERIFY_EXCEPTION_THROWN(s.mapAfter(4), InvalidArgument);
  }

  void rerunFromAStepReplacesOnlyTheStepsAfterIt() {
    RegistrationOptions options;
    options.evaluate_accuracy = false;
    RegistrationSession s(sampleData(), options);
    s.runTo(4);
    const Pose pose2 = s.poseOf(2);
    const Pose pose4 = s.poseOf(4);
    RegistrationOptions other = options;
    other.filter = "odometry";
    s.resetAfter(2, other);
    QCOMPARE(s.completedSteps(), 3);
    QVERIFY(sameCells(s.currentMap(), s.mapAfter(2)));
    s.runTo(4);
    QCOMPARE(s.record(2).filter, std::string("rbf"));
    QCOMPARE(s.record(3).filter, std::string("odometry"));
    QVERIFY(!s.record(4).match.attempted);
    QVERIFY(s.poseOf(2).position.isApprox(pose2.position));
    // Odometry continues from stop 2's registered pose: not the registered stop 4.
    QVERIFY(s.poseOf(4).translationDistance(pose4) > 1e-4);
    // Back to rbf from step 2: the same steps as the first run (deterministic).
    s.rerunFrom(2, options);
    QVERIFY(s.finished());
    QVERIFY(s.poseOf(4).translationDistance(pose4) < 1e-9);
    QVERIFY_EXCEPTION_THROWN(s.resetAfter(8, options), InvalidArgument);
  }

  void cancelledRunKeepsTheCompletedSteps() {
    RegistrationOptions options = sampleOptions("rbf");
    options.evaluate_accuracy = false;
    RegistrationSession s(sampleData(), options);
    CancelAfter cancel(5);  // 3 updates per step with a match: cancels in step 1 or 2
    QVERIFY_EXCEPTION_THROWN(s.runTo(5, cancel), Cancelled);
    const int done = s.completedSteps();
    QVERIFY(done >= 1 && done < 5);
    QCOMPARE(s.history().steps(), done);
    QCOMPARE(s.currentMap().sweepCount(), done);
    QVERIFY(sameCells(s.currentMap(), s.mapAfter(done - 1)));
    s.runTo(3);
    QCOMPARE(s.completedSteps(), 4);
    const RegistrationSession& full = finishedSession("rbf");
    QVERIFY(s.poseOf(3).translationDistance(full.poseOf(3)) < 1e-9);
  }

  void poorMatchIsReportedAndFallsBackToThePrior() {
    RegistrationOptions options;
    options.evaluate_accuracy = false;
    options.matcher.max_fitness = 1e-7;  // no real match fits this well
    RegistrationSession s(sampleData(), options);
    s.runTo(1);
    const StepRecord& r = s.record(1);
    QVERIFY(r.match.attempted);
    QVERIFY(!r.match.accepted);
    QVERIFY(QString::fromStdString(r.match.reason).contains("fitness"));
    QVERIFY(!r.measurement.has_value());
    QVERIFY(!r.measurement_used);
    QVERIFY(r.posterior.mean.position.isApprox(r.prior.mean.position));
  }

  void worldCloudIsTheStopAtItsPosterior() {
    const RegistrationSession& s = finishedSession("rbf");
    const Cloud robot = s.robotCloud(3);
    const Cloud world = s.worldCloud(3);
    QCOMPARE(world.size(), robot.size());
    const Eigen::Vector3d want = s.poseOf(3).transformPoint(robot.points[100].cast<double>());
    QVERIFY((world.points[100].cast<double>() - want).norm() < 1e-5);
  }

  void invalidOptionsAreRejected() {
    RegistrationOptions o;
    o.filter = "kalman";
    QVERIFY_EXCEPTION_THROWN(RegistrationSession(sampleData(), o), InvalidArgument);
    o = {};
    o.schedule.clear();
    QVERIFY_EXCEPTION_THROWN(RegistrationSession(sampleData(), o), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(RegistrationSession(nullptr), InvalidArgument);
  }
};

PVGRID_SESSION_SUITE(TestRegistrationSession);
#include "TestRegistrationSession.moc"
