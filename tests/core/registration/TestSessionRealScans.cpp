// The registration session on the real 3DTK scans (../shared/realdata/3dtk-nodding-laser):
// recovery of perturbed odometry, sharpness of the map against the .frames map, agreement with
// the .frames poses. Skipped when the real data is absent.

#include <QtTest>

#include <memory>

#include "SessionTestMain.h"
#include "TestData.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/registration/RegistrationSession.h"

using namespace pvgrid;

namespace {

std::shared_ptr<const Dataset> realScans() {
  static std::shared_ptr<const Dataset> dataset;
  if (!dataset) {
    const std::string folder = test::realDataPath("3dtk-nodding-laser");
    if (folder.empty())
      return nullptr;
    dataset = std::make_shared<Dataset>(loadDataset(folder));
  }
  return dataset;
}

/// The options the real-scan tests use: the defaults (GICP, the default schedule, hits within
/// 15 m) with odometry floors wide enough for the perturbation test (`pvgrid build --filter rbf
/// --odometry-floor 0.1,3`). Until 18 December 2026 they also needed point-to-plane, a 3 cm
/// last stage and the 15 m cut.
RegistrationOptions realScanOptions() {
  RegistrationOptions o;
  o.compute_gradient = false;
  // The odometry model admits the perturbation (20 cm, 5 degrees): a prior that claims a few
  // millimetres would be trusted over the match, by design of the Bayesian fusion.
  o.filter_options.odometry_floor_translation = 0.10;
  o.filter_options.odometry_floor_rotation = degToRad(3.0);
  return o;
}

/// Stops 1.. moved by up to 20 cm and 5 degrees (alternating signs), U_k recomputed.
std::shared_ptr<const Dataset> perturbed(const Dataset& original) {
  auto d = std::make_shared<Dataset>(original);
  std::vector<Pose> poses;
  for (std::size_t k = 0; k < d->stops.size(); ++k)
    poses.push_back(d->odometryPose(k));
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const double s = (k % 2) ? 1.0 : -1.0;
    // |(0.12, -0.16, 0)| = 20 cm; yaw 5 degrees, roll and pitch 1.5 degrees.
    const Pose offset = Pose::fromXyzRpy(0.12 * s, -0.16 * s, 0.0, degToRad(1.5) * s,
                                         -degToRad(1.5) * s, degToRad(5.0) * s);
    poses[k] = poses[k].compose(offset);
  }
  for (std::size_t k = 1; k < poses.size(); ++k)
    d->stops[k].odometry = Pose::between(poses[k - 1], poses[k]);
  return d;
}

/// The unperturbed session, run once for all tests.
const RegistrationSession& registered() {
  static std::unique_ptr<RegistrationSession> session;
  if (!session) {
    session = std::make_unique<RegistrationSession>(realScans(), realScanOptions());
    session->runAll();
  }
  return *session;
}

/// Occupied cells at 5 cm (relaxed, sigma_pose 0) of the scans at the given poses.
std::size_t occupiedCellsAt(const Dataset& d, const std::vector<Pose>& poses) {
  VoxelGrid grid(RegistrationOptions::defaultOccupancy());
  for (std::size_t k = 0; k < d.stops.size(); ++k)
    grid.integrate(d.stopCloud(k).transformed(poses[k]), static_cast<int>(k), d.sensor);
  return grid.counts().occupied;
}

/// Occupied cells at 5 cm with the session's poses and with the .frames poses.
struct Sharpness {
  std::size_t with_ours = 0;
  std::size_t with_frames = 0;
};

Sharpness sharpnessAgainstFrames(const RegistrationSession& s) {
  const Dataset& d = s.dataset();
  std::vector<Pose> frames;
  std::vector<Pose> ours;
  for (int k = 0; k < s.stepCount(); ++k) {
    frames.push_back(*d.stops[static_cast<std::size_t>(k)].reference);
    ours.push_back(s.poseOf(k));
  }
  return {occupiedCellsAt(d, ours), occupiedCellsAt(d, frames)};
}

}  // namespace

class TestSessionRealScans : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (!realScans())
      QSKIP("real data not available (../shared/realdata/3dtk-nodding-laser)");
  }

  void posesAgreeWithTheFramesWithinFiveCentimetresAndOneAndAHalfDegrees() {
    const RegistrationSession& s = registered();
    for (int k = 1; k < s.stepCount(); ++k) {
      const StepRecord& r = s.record(k);
      QVERIFY2(r.match.accepted, r.match.reason.c_str());
      QVERIFY(r.reference_error.has_value());
      qInfo(
          "scan %d: %.1f mm / %.3f deg from .frames (odometry %.1f mm / %.3f deg); match %.0f "
          "ms",
          k, r.reference_error->translation_m * 1e3, r.reference_error->rotation_deg,
          poseError(s.dataset().odometryPose(k), *s.dataset().stops[k].reference).translation_m *
              1e3,
          poseError(s.dataset().odometryPose(k), *s.dataset().stops[k].reference).rotation_deg,
          r.timings.matching_ms);
      QVERIFY(r.reference_error->translation_m < 0.05);
      QVERIFY(r.reference_error->rotation_deg < 1.5);
    }
  }

  void defaultOptionsAcceptEveryMatchWithinTheFramesTargets() {
    // What `pvgrid build --filter rbf` and the workbench run: GICP, the default schedule.
    RegistrationOptions options;
    options.compute_gradient = false;
    RegistrationSession s(realScans(), options);
    s.runAll();
    for (int k = 1; k < s.stepCount(); ++k) {
      const StepRecord& r = s.record(k);
      qInfo("scan %d (defaults): %.1f mm / %.3f deg from .frames, %d iterations in %d stages", k,
            r.reference_error->translation_m * 1e3, r.reference_error->rotation_deg,
            r.match.iterations, r.match.stages);
      // Stop 1's correspondences flip between two sets at the end; that is convergence.
      QVERIFY2(r.match.accepted, r.match.reason.c_str());
      QVERIFY(r.reference_error->translation_m < 0.05);
      QVERIFY(r.reference_error->rotation_deg < 1.5);
    }
    const Sharpness n = sharpnessAgainstFrames(s);
    qInfo("occupied cells at 5 cm (defaults): %zu with our poses, %zu with .frames (%+.2f %%)",
          n.with_ours, n.with_frames, 100.0 * (double(n.with_ours) / double(n.with_frames) - 1.0));
    QVERIFY(double(n.with_ours) <= 1.01 * double(n.with_frames));
  }

  void perturbedOdometryConvergesToTheSamePoses() {
    const RegistrationSession& s = registered();
    RegistrationSession p(perturbed(s.dataset()), realScanOptions());
    p.runAll();
    for (int k = 1; k < s.stepCount(); ++k) {
      const PoseError start = poseError(p.dataset().odometryPose(k), s.dataset().odometryPose(k));
      const PoseError e = poseError(p.poseOf(k), s.poseOf(k));
      qInfo("scan %d: odometry moved %.0f mm / %.2f deg; registered %.2f mm / %.3f deg apart", k,
            start.translation_m * 1e3, start.rotation_deg, e.translation_m * 1e3, e.rotation_deg);
      QVERIFY(start.translation_m > 0.1);
      QVERIFY2(p.record(k).match.accepted, p.record(k).match.reason.c_str());
      QVERIFY(e.translation_m < 0.01);
      QVERIFY(e.rotation_deg < 0.2);
    }
  }

  void mapIsAtLeastAsSharpAsTheFramesMap() {
    const RegistrationSession& s = registered();
    const Sharpness n = sharpnessAgainstFrames(s);
    qInfo(
        "occupied cells at 5 cm: %zu with our poses, %zu with .frames (%+.2f %%), %zu in the "
        "session's map (posterior sigma)",
        n.with_ours, n.with_frames, 100.0 * (double(n.with_ours) / double(n.with_frames) - 1.0),
        s.currentMap().counts().occupied);
    QVERIFY(double(n.with_ours) <= 1.01 * double(n.with_frames));
  }
};

PVGRID_SESSION_SUITE(TestSessionRealScans);
#include "TestSessionRealScans.moc"
