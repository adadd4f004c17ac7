#include <QtTest>

#include <cmath>

#include "pvgrid/Units.h"
#include "pvgrid/analysis/Metrics.h"
#include "pvgrid/analysis/SurfaceVoxels.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;

namespace {

constexpr double kResolution = 0.05;

/// A 2 x 1.5 x 1 m room with one box turned by 30 degrees.
Scene smallScene() {
  Scene scene;
  Aabb room;
  room.min = Eigen::Vector3d(0, 0, 0);
  room.max = Eigen::Vector3d(2.0, 1.5, 1.0);
  scene.room = room;
  SceneBox box;
  box.center = Eigen::Vector3d(1.0, 0.7, 0.2);
  box.size = Eigen::Vector3d(0.4, 0.3, 0.4);
  box.yaw = degToRad(30.0);
  scene.boxes.push_back(box);
  return scene;
}

/// A grid whose occupied cells are exactly `keys` shifted by `shift` cells.
VoxelGrid gridOf(const std::vector<VoxelKey>& keys, const VoxelKey& shift = {}) {
  OccupancyOptions o;
  o.resolution = kResolution;
  VoxelGrid grid(o);
  for (const VoxelKey& k : keys)
    grid.setLogOdds({k.x + shift.x, k.y + shift.y, k.z + shift.z}, logOddsOf(0.9));
  return grid;
}

}  // namespace

class TestMetrics : public QObject {
  Q_OBJECT
 private slots:
  void surfacesAreVoxelizedIntoTheCellsTheyCross() {
    Scene scene = smallScene();
    scene.boxes.clear();
    const std::vector<VoxelKey> g = voxelizeSceneSurfaces(scene, kResolution);
    // The inner faces of a 40 x 30 x 20 cell room: all boundary cells of that block, and the
    // faces on cell boundaries at x = 2, y = 1.5, z = 1 fall into the cells inside the room.
    const std::size_t expected = 40 * 30 * 20 - 38 * 28 * 18;
    QCOMPARE(g.size(), expected);
    for (const VoxelKey& k : g)
      QVERIFY(k.x >= 0 && k.y >= 0 && k.z >= 0 && k.x < 40 && k.y < 30 && k.z < 20);
  }
  void perfectVoxelizationGivesF1One() {
    const Scene scene = smallScene();
    const std::vector<VoxelKey> g = voxelizeSceneSurfaces(scene, kResolution);
    const VoxelGrid grid = gridOf(g);
    for (TruthRegion region : {TruthRegion::Everything, TruthRegion::ObservedBounds}) {
      AccuracyOptions o;
      o.region = region;
      const AccuracyMetrics m = evaluateAccuracy(grid, scene, o);
      QCOMPARE(m.occupied_cells, g.size());
      QCOMPARE(m.truth_cells, g.size());
      QCOMPARE(m.precision, 1.0);
      QCOMPARE(m.recall, 1.0);
      QCOMPARE(m.f1, 1.0);
      QCOMPARE(m.iou, 1.0);
    }
  }
  void mapShiftedByThreeCellsHasLowPrecision() {
    const Scene scene = smallScene();
    const std::vector<VoxelKey> g = voxelizeSceneSurfaces(scene, kResolution);
    const VoxelGrid grid = gridOf(g, {3, 3, 3});
    AccuracyOptions o;
    o.region = TruthRegion::Everything;
    const AccuracyMetrics m = evaluateAccuracy(grid, scene, o);
    qInfo("shifted by (3, 3, 3) cells: precision %.4f recall %.4f F1 %.4f IoU %.4f", m.precision,
          m.recall, m.f1, m.iou);
    // What stays near G are the shifted cells that land next to another face of this small
    // room (about 14 %), against 100 % unshifted.
    QVERIFY(m.precision < 0.2);
    QVERIFY(m.recall < 0.2);
    QVERIFY(m.iou < 0.05);
    // One cell of shift stays within the tolerance: precision and recall near 1, IoU low.
    const AccuracyMetrics one = evaluateAccuracy(gridOf(g, {1, 0, 0}), scene, o);
    QVERIFY(one.precision > 0.99 && one.recall > 0.99);
    QVERIFY(one.iou < 0.8);
  }
  void unseenSurfacesOutsideTheObservedBoundsDoNotCountAgainstRecall() {
    const Scene scene = smallScene();
    std::vector<VoxelKey> floor;
    for (const VoxelKey& k : voxelizeSceneSurfaces(scene, kResolution))
      if (k.z == 0)
        floor.push_back(k);
    const VoxelGrid grid = gridOf(floor);
    const AccuracyMetrics seen = evaluateAccuracy(grid, scene);  // ObservedBounds
    QCOMPARE(seen.precision, 1.0);
    QCOMPARE(seen.recall, 1.0);
    AccuracyOptions all;
    all.region = TruthRegion::Everything;
    const AccuracyMetrics everything = evaluateAccuracy(grid, scene, all);
    QCOMPARE(everything.precision, 1.0);
    QVERIFY(everything.recall < 0.5);
  }
  void compressionIsLog10OfPointsPerOccupiedCell() {
    const CompressionMetrics c = compression(123456, 1234, 123456 * kRawPointBytes, 50000);
    QVERIFY(std::abs(c.log10_ratio - std::log10(123456.0 / 1234.0)) < 1e-12);
    QCOMPARE(compression(100000, 1000, 0, 0).log10_ratio, 2.0);  // "two decades"
    const VoxelGrid grid = gridOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
    const CompressionMetrics g = compressionOf(4000, grid);
    QCOMPARE(g.occupied_cells, std::size_t(4));
    QVERIFY(std::abs(g.log10_ratio - 3.0) < 1e-12);
    QCOMPARE(g.raw_bytes, std::size_t(48000));
    QCOMPARE(g.map_bytes, grid.memoryBytes());
    QVERIFY(std::isinf(compression(10, 0, 0, 0).log10_ratio));
  }
  void cellSetsCompareWithToleranceIgnoringDuplicates() {
    // O = {a, a, b}, G = {c, d}: a is one cell from c, b and d are far from everything.
    const std::vector<VoxelKey> occupied = {{0, 0, 0}, {0, 0, 0}, {5, 0, 0}};
    const std::vector<VoxelKey> truth = {{1, 1, -1}, {10, 0, 0}};
    const AccuracyMetrics m = compareCellSets(occupied, truth, 1);
    QCOMPARE(m.occupied_cells, std::size_t(2));
    QCOMPARE(m.truth_cells, std::size_t(2));
    QCOMPARE(m.occupied_near_truth, std::size_t(1));
    QCOMPARE(m.truth_near_occupied, std::size_t(1));
    QCOMPARE(m.intersection, std::size_t(0));
    QCOMPARE(m.union_cells, std::size_t(4));
    QCOMPARE(m.precision, 0.5);
    QCOMPARE(m.recall, 0.5);
    QCOMPARE(m.f1, 0.5);
    QCOMPARE(m.iou, 0.0);
    // Without tolerance nothing matches; with 5 cells b reaches d too.
    QCOMPARE(compareCellSets(occupied, truth, 0).occupied_near_truth, std::size_t(0));
    QCOMPARE(compareCellSets(occupied, truth, 5).occupied_near_truth, std::size_t(2));
    // Identical sets: everything matches, also exactly.
    const AccuracyMetrics same = compareCellSets(truth, truth, 0);
    QCOMPARE(same.f1, 1.0);
    QCOMPARE(same.iou, 1.0);
  }

  void farApartCellSetsGiveTheSameCounts() {
    // A set spanning more cells than a bitmap would hold takes the hashed path: same rules.
    const std::vector<VoxelKey> occupied = {{0, 0, 0}, {0, 0, 0}, {500000000, 0, 0}};
    const std::vector<VoxelKey> truth = {{1, 1, -1}, {500000001, 0, 0}, {-400000000, 7, 7}};
    const AccuracyMetrics m = compareCellSets(occupied, truth, 1);
    QCOMPARE(m.occupied_cells, std::size_t(2));
    QCOMPARE(m.truth_cells, std::size_t(3));
    QCOMPARE(m.occupied_near_truth, std::size_t(2));
    QCOMPARE(m.truth_near_occupied, std::size_t(2));
    QCOMPARE(m.intersection, std::size_t(0));
  }

  void poseErrorInMetresAndDegrees() {
    const Pose truth = Pose::fromXyzRpy(1.0, 2.0, 0.5, 0.0, 0.0, degToRad(20.0));
    const Pose estimate = Pose::fromXyzRpy(4.0, 6.0, 0.5, 0.0, 0.0, degToRad(32.5));
    const PoseError e = poseError(estimate, truth);
    QVERIFY(std::abs(e.translation_m - 5.0) < 1e-12);
    QVERIFY(std::abs(e.rotation_deg - 12.5) < 1e-9);
    QCOMPARE(poseError(truth, truth).translation_m, 0.0);
  }
};

int runTestMetrics(int argc, char** argv) {
  TestMetrics t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestMetrics.moc"
