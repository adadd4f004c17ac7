#include <QtTest>

#include <algorithm>

#include <octomap/OcTree.h>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "TestData.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/SensorModel.h"

using namespace pvgrid;

namespace {

/// scan000 of the 3DTK nodding-laser data, read once.
const Cloud& scan000() {
  static const Cloud cloud =
      test::readThreeDtkScanInline(test::realDataPath("3dtk-nodding-laser/scan000.3d"));
  return cloud;
}

OccupancyOptions crispAt(double resolution, int threads) {
  OccupancyOptions o;
  o.resolution = resolution;
  o.threads = threads;
  o.no_return_free_length = 0.0;  // OctoMap gets the hits only
  return o;
}

}  // namespace

class TestRealScans : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    if (scan000().empty())
      QSKIP("../shared/realdata/3dtk-nodding-laser is not available");
    QVERIFY(scan000().hitCount() > 78000);
  }
  void crispMatchesOctomapCellByCellOnRealScan() {
    VoxelGrid grid(crispAt(0.10, 1));
    grid.integrate(scan000(), 0);
    octomap::OcTree tree(0.10);
    tree.insertPointCloud(test::octomapHits(scan000()), octomap::point3d(0, 0, 0));
    const test::OctomapAgreement a = test::compareWithOctomap(grid, tree);
    qInfo(
        "0.10 m: pvgrid %zu occupied / %zu free, OctoMap %zu / %zu, same state %zu of %zu "
        "(%.7f), bitwise equal log-odds %zu",
        a.pvgrid_occupied, a.pvgrid_free, a.octomap_occupied, a.octomap_free, a.same_state,
        a.union_cells, a.ratio(), a.same_log_odds);
    QVERIFY(a.ratio() >= 0.999);
    QCOMPARE(a.pvgrid_occupied, a.octomap_occupied);
    QCOMPARE(a.pvgrid_free, a.octomap_free);
    QCOMPARE(a.same_log_odds, a.union_cells);
  }
  void twoSweepsMatchOctomapIncludingRepeatedCells() {
    // The same scan twice from a shifted origin: second-sweep updates of existing cells.
    Cloud shifted = scan000();
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      shifted.points[i] += Eigen::Vector3f(0.31f, -0.17f, 0.05f);
      shifted.origins[i] += Eigen::Vector3f(0.31f, -0.17f, 0.05f);
    }
    VoxelGrid grid(crispAt(0.20, 2));
    grid.integrate(scan000(), 0);
    grid.integrate(shifted, 1);
    octomap::OcTree tree(0.20);
    tree.insertPointCloud(test::octomapHits(scan000()), octomap::point3d(0, 0, 0));
    tree.insertPointCloud(test::octomapHits(shifted), octomap::point3d(0.31f, -0.17f, 0.05f));
    const test::OctomapAgreement a = test::compareWithOctomap(grid, tree);
    qInfo("0.20 m, 2 sweeps: same state %zu of %zu, bitwise equal log-odds %zu", a.same_state,
          a.union_cells, a.same_log_odds);
    QCOMPARE(a.same_log_odds, a.union_cells);
  }
  void crispMapKeepsEveryBlockInPaletteMode() {
    // Crisp log-odds are clamped sums of two constants: a few distinct values per block, so no
    // block of a crisp map falls back to one float per cell, and cells take about a byte.
    Cloud shifted = scan000();
    for (std::size_t i = 0; i < shifted.size(); ++i) {
      shifted.points[i] += Eigen::Vector3f(0.08f, 0.05f, 0.0f);
      shifted.origins[i] += Eigen::Vector3f(0.08f, 0.05f, 0.0f);
    }
    VoxelGrid grid(crispAt(0.05, 2));
    grid.integrate(scan000(), 0);
    grid.integrate(shifted, 1);
    std::size_t cells = 0;
    int largest_palette = 0;
    for (const Block& block : grid.blocks()) {
      QVERIFY(!block.storesRawValues());
      largest_palette = std::max(largest_palette, block.paletteSize());
      cells += static_cast<std::size_t>(block.observedCount());
    }
    const double bytes_per_cell = static_cast<double>(grid.memoryBytes()) / cells;
    qInfo("0.05 m, 2 sweeps: %zu cells, %.2f bytes per cell, largest palette %d", cells,
          bytes_per_cell, largest_palette);
    QVERIFY(largest_palette <= 16);
    QVERIFY(bytes_per_cell < 3.0);
  }
  void threadCountDoesNotChangeTheResult() {
    VoxelGrid one(crispAt(0.05, 1));
    VoxelGrid four(crispAt(0.05, 4));
    one.integrate(scan000(), 0);
    four.integrate(scan000(), 0);
    QVERIFY(one.counts().observed() > 1000000);
    QVERIFY(test::sameCells(one, four));
    QVERIFY(test::sameCells(four, one));
  }
  void relaxedWithTinySigmaEqualsCrisp() {
    // 3DTK points with a coordinate of exactly 0 lie on cell boundaries, where a Gaussian of any
    // width rightly puts half of the hit on each side; a small shift moves the points off the
    // boundaries, and then relaxed mode must reproduce crisp mode exactly.
    // (A shifted float can still land exactly on a boundary, so such end points are left out.)
    const Eigen::Vector3f shift(0.0123f, 0.0071f, 0.0037f);
    Cloud cloud;
    for (std::size_t i = 0; i < scan000().size(); ++i) {
      const Eigen::Vector3f p = scan000().points[i] + shift;
      const Eigen::Array3d cells = p.cast<double>().array() * 10.0;
      if (((cells - cells.round()).abs() < 1e-5).any())
        continue;
      cloud.add(p, scan000().origins[i] + shift, scan000().kinds[i]);
    }
    SensorModel sensor;
    sensor.sigma_near = 1e-9;
    sensor.sigma_far = 1e-9;
    OccupancyOptions relaxed = crispAt(0.10, 2);
    relaxed.mode = OccupancyMode::Relaxed;
    VoxelGrid crisp_grid(crispAt(0.10, 1));
    VoxelGrid relaxed_grid(relaxed);
    crisp_grid.integrate(cloud, 0);
    relaxed_grid.integrate(cloud, 0, sensor);
    QVERIFY(crisp_grid.counts().occupied > 10000);
    QVERIFY(test::sameCells(crisp_grid, relaxed_grid));
    QVERIFY(test::sameCells(relaxed_grid, crisp_grid));
  }
};

PVGRID_MAP_SUITE(TestRealScans);
#include "TestRealScans.moc"
