#include <QtTest>

#include <cmath>
#include <random>
#include <string>

#include "AnalysisFixtures.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Sampling.h"

using namespace pvgrid;

namespace {

/// Every cell of `v` equals the grid's cell: probability (as float) and unknown mask.
int mismatches(const VoxelGrid& grid, const DenseVolume& v) {
  int bad = 0;
  const Lattice& l = v.lattice;
  for (int k = 0; k < l.dims.z(); ++k)
    for (int j = 0; j < l.dims.y(); ++j)
      for (int i = 0; i < l.dims.x(); ++i) {
        const VoxelKey key{l.first_key.x + i, l.first_key.y + j, l.first_key.z + k};
        const CellView c = grid.cell(key);
        if (v.isUnknown(i, j, k) == c.observed)
          ++bad;
        else if (v.at(i, j, k) != static_cast<float>(grid.probability(key)))
          ++bad;
        else if (!l.position(i, j, k).isApprox(grid.centerOf(key), 1e-12))
          ++bad;
      }
  return bad;
}

}  // namespace

class TestDenseVolume : public QObject {
  Q_OBJECT
 private slots:
  void exportMatchesGridCellByCellWithUnknownMask() {
    const VoxelGrid grid = test::randomGrid(7, 400, {-20, -13, -5}, {17, 9, 6});
    const CellBox b = grid.bounds();
    DenseExportOptions o;
    o.padding_cells = 2;
    const DenseVolume v = exportObservedVolume(grid, o);
    QCOMPARE(v.lattice.dims,
             Eigen::Vector3i(b.max.x - b.min.x + 5, b.max.y - b.min.y + 5, b.max.z - b.min.z + 5));
    QCOMPARE(v.lattice.first_key, (VoxelKey{b.min.x - 2, b.min.y - 2, b.min.z - 2}));
    QVERIFY(v.lattice.origin.isApprox(grid.centerOf(v.lattice.first_key)));
    QCOMPARE(v.lattice.spacing, 0.1);
    QCOMPARE(mismatches(grid, v), 0);
    QCOMPARE(v.lattice.cellCount() - v.unknownCount(), grid.counts().observed());
    // x fastest: cell (1, 0, 0) follows cell (0, 0, 0).
    QCOMPARE(v.lattice.index(1, 0, 0), std::size_t(1));
    QCOMPARE(v.lattice.index(0, 1, 0), std::size_t(v.lattice.dims.x()));
  }
  void smallBoxOfLargeMapMatchesToo() {
    // Many blocks, small box: the export looks up the box's blocks instead of visiting all.
    const VoxelGrid grid = test::randomGrid(11, 20000, {-200, -200, -40}, {200, 200, 40});
    QVERIFY(grid.blockCount() > 1000);
    CellBox box;
    box.min = {-9, -3, -7};
    box.max = {5, 12, 2};
    const DenseVolume v = exportDenseVolume(grid, box);
    QCOMPARE(v.lattice.dims, Eigen::Vector3i(15, 16, 10));
    QCOMPARE(mismatches(grid, v), 0);
    QVERIFY(v.unknownCount() < v.lattice.cellCount());  // some cells observed
  }
  void unknownCellsHoldThePrior() {
    VoxelGrid grid;
    grid.setLogOdds({0, 0, 0}, logOddsOf(0.9));
    grid.setLogOdds({2, 0, 0}, logOddsOf(0.2));
    const DenseVolume v = exportObservedVolume(grid);
    QCOMPARE(v.lattice.dims, Eigen::Vector3i(3, 1, 1));
    QCOMPARE(v.at(1, 0, 0), 0.5f);
    QVERIFY(v.isUnknown(1, 0, 0));
    QVERIFY(!v.isUnknown(0, 0, 0) && !v.isUnknown(2, 0, 0));
    QVERIFY(std::abs(v.at(0, 0, 0) - 0.9f) < 1e-6f);
  }
  void metricRegionCoversTheCellsItTouches() {
    const VoxelGrid grid = test::randomGrid(3, 200, {0, 0, 0}, {30, 30, 30});
    Aabb region;
    region.min = Eigen::Vector3d(0.05, 0.25, 1.0);   // resolution 0.1: cells 0, 2, 10
    region.max = Eigen::Vector3d(0.95, 0.55, 1.01);  // cells 9, 5, 10
    const DenseVolume v = exportDenseVolume(grid, region);
    QCOMPARE(v.lattice.dims, Eigen::Vector3i(10, 4, 1));
    QCOMPARE(v.lattice.first_key, (VoxelKey{0, 2, 10}));
    QCOMPARE(mismatches(grid, v), 0);
  }
  void absurdSizeIsRefusedNamingDims() {
    VoxelGrid grid;
    CellBox box;
    box.min = {0, 0, 0};
    box.max = {1999, 1999, 1999};
    try {
      exportDenseVolume(grid, box);
      QFAIL("no exception");
    } catch (const InvalidArgument& e) {
      QVERIFY2(std::string(e.what()).find("2000 x 2000 x 2000") != std::string::npos, e.what());
    }
    QCOMPARE(exportObservedVolume(grid).lattice.cellCount(), std::size_t(0));
  }
  void trilinearSamplingInterpolatesAndMasks() {
    VoxelGrid grid;  // resolution 0.05
    grid.setLogOdds({0, 0, 0}, logOddsOf(0.9));
    grid.setLogOdds({1, 0, 0}, logOddsOf(0.3));
    grid.setLogOdds({0, 1, 0}, logOddsOf(0.7));
    CellBox box;
    box.min = {0, 0, 0};
    box.max = {2, 1, 0};
    const DenseVolume v = exportDenseVolume(grid, box);
    const double p00 = v.at(0, 0, 0), p10 = v.at(1, 0, 0), p01 = v.at(0, 1, 0);
    // At a centre: exactly the cell, not masked even though neighbours are unknown.
    ProbabilitySample s = sampleTrilinear(v, grid.centerOf({0, 0, 0}), UnknownHandling::Masked);
    QCOMPARE(s.probability, p00);
    QVERIFY(s.valid());
    // Midway between two observed centres: their mean.
    s = sampleTrilinear(v, Eigen::Vector3d(0.05, 0.025, 0.025));
    QVERIFY(std::abs(s.probability - 0.5 * (p00 + p10)) < 1e-12);
    QCOMPARE(s.unknown_weight, 0.0);
    // A quarter of the way from (1,0,0) to the unknown (2,0,0): prior enters with weight 1/4.
    s = sampleTrilinear(v, Eigen::Vector3d(0.0875, 0.025, 0.025), UnknownHandling::AsPrior);
    QVERIFY(std::abs(s.probability - (0.75 * p10 + 0.25 * 0.5)) < 1e-9);
    QVERIFY(std::abs(s.unknown_weight - 0.25) < 1e-9);
    QVERIFY(s.valid());
    s = sampleTrilinear(v, Eigen::Vector3d(0.0875, 0.025, 0.025), UnknownHandling::Masked);
    QVERIFY(s.inside && s.masked && !s.valid());
    // Bilinear in the xy-plane of centres.
    s = sampleTrilinear(v, Eigen::Vector3d(0.035, 0.045, 0.025));
    const double tx = 0.2, ty = 0.4;
    const double expected =
        (1 - tx) * (1 - ty) * p00 + tx * (1 - ty) * p10 + (1 - tx) * ty * p01 + tx * ty * 0.5;
    QVERIFY(std::abs(s.probability - expected) < 1e-9);
    // Outside.
    s = sampleTrilinear(v, Eigen::Vector3d(-0.1, 0.0, 0.0));
    QVERIFY(!s.inside);
  }
  void gridSamplingEqualsDenseSampling() {
    const VoxelGrid grid = test::randomGrid(5, 3000, {0, 0, 0}, {19, 19, 19});
    CellBox box;
    box.min = {0, 0, 0};
    box.max = {19, 19, 19};
    const DenseVolume v = exportDenseVolume(grid, box);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(0.05, 1.95);  // centres 0.05 .. 1.95
    for (int n = 0; n < 500; ++n) {
      const Eigen::Vector3d p(u(rng), u(rng), u(rng));
      const ProbabilitySample a = sampleTrilinear(v, p), b = sampleTrilinear(grid, p);
      QVERIFY(a.inside && b.inside);
      QVERIFY(std::abs(a.probability - b.probability) < 1e-6);
      QVERIFY(std::abs(a.unknown_weight - b.unknown_weight) < 1e-12);
    }
  }
};

int runTestDenseVolume(int argc, char** argv) {
  TestDenseVolume t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestDenseVolume.moc"
