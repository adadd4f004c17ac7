#include <QtTest>

#include <cmath>
#include <cstring>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/Coarsen.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;

namespace {

/// A wavy wall around the origin seen from one sensor position: occupied and free cells, some
/// free space pruned by OctoMap.
Cloud wavyRoom() {
  Cloud cloud;
  const Eigen::Vector3f origin(0.02f, -0.03f, 0.4f);
  for (int i = 0; i < 6000; ++i) {
    const float a = 0.00105f * static_cast<float>(i);
    const float z = 0.05f + 0.9f * static_cast<float>(i % 37) / 37.0f;
    cloud.add(Eigen::Vector3f(2.1f * std::cos(a), 1.4f * std::sin(a), z + 0.1f * std::sin(9 * a)),
              origin, BeamKind::Hit);
  }
  return cloud;
}

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

}  // namespace

/// coarsenGrid: OctoMap's inner-node (maxChild) values, 2^levels cells at a time.
class TestCoarsen : public QObject {
  Q_OBJECT
 private slots:
  void levelZeroIsAnExactCopy() {
    VoxelGrid grid;
    grid.integrate(wavyRoom(), 0);
    const VoxelGrid copy = coarsenGrid(grid, 0);
    QVERIFY(test::sameCells(grid, copy));
    QCOMPARE(copy.sweepCount(), 1);
  }

  void coarseCellsEqualOctomapInnerNodesAtThatDepth() {
    const Cloud cloud = wavyRoom();
    VoxelGrid grid;
    grid.integrate(cloud, 0);
    octomap::OcTree tree(grid.resolution());
    tree.insertPointCloud(test::octomapHits(cloud), octomap::point3d(0.02f, -0.03f, 0.4f));
    QCOMPARE(test::compareWithOctomap(grid, tree).ratio(), 1.0);

    for (const int levels : {1, 2, 3}) {
      const VoxelGrid coarse = coarsenGrid(grid, levels);
      QCOMPARE(coarse.resolution(), grid.resolution() * (1 << levels));
      const unsigned depth = tree.getTreeDepth() - static_cast<unsigned>(levels);
      std::size_t expected_cells = 0;
      std::size_t same = 0;
      for (auto it = tree.begin_leafs(depth); it != tree.end_leafs(); ++it) {
        // A leaf above `depth` (pruned) stands for (2^(depth - its depth))^3 coarse cells.
        const int per_axis = 1 << (depth - it.getDepth());
        const double half = 0.5 * it.getSize();
        for (int i = 0; i < per_axis; ++i) {
          for (int j = 0; j < per_axis; ++j) {
            for (int k = 0; k < per_axis; ++k) {
              const Eigen::Vector3d centre(it.getX() - half + (i + 0.5) * coarse.resolution(),
                                           it.getY() - half + (j + 0.5) * coarse.resolution(),
                                           it.getZ() - half + (k + 0.5) * coarse.resolution());
              const CellView cell = coarse.cell(centre);
              ++expected_cells;
              if (cell.observed && sameBits(cell.log_odds, it->getLogOdds()))
                ++same;
            }
          }
        }
      }
      QVERIFY(expected_cells > 100);
      QCOMPARE(same, expected_cells);
      QCOMPARE(coarse.counts().observed(), expected_cells);
    }
  }

  void coarseCellIsOccupiedWhenAnyChildIs() {
    VoxelGrid grid;
    grid.setLogOdds({0, 0, 0}, -2.0f);
    grid.setLogOdds({1, 1, 1}, 1.5f);
    grid.setLogOdds({-1, 0, 0}, -1.0f);
    const VoxelGrid coarse = coarsenGrid(grid, 1);
    QCOMPARE(coarse.cell(VoxelKey{0, 0, 0}).log_odds, 1.5f);
    QCOMPARE(coarse.cell(VoxelKey{-1, 0, 0}).log_odds, -1.0f);
    QVERIFY(!coarse.cell(VoxelKey{1, 0, 0}).observed);
    QCOMPARE(coarse.counts().observed(), std::size_t(2));
    QCOMPARE(coarse.counts().occupied, std::size_t(1));
  }

  void invalidLevelsAreRejected() {
    VoxelGrid grid;
    QVERIFY_EXCEPTION_THROWN(coarsenGrid(grid, 7), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(coarsenGrid(grid, -1), InvalidArgument);
    OccupancyOptions options;
    options.resolution = 0.2;
    VoxelGrid coarse_already(options);
    QVERIFY_EXCEPTION_THROWN(coarsenGrid(coarse_already, 3), InvalidArgument);
  }
};

PVGRID_MAP_SUITE(TestCoarsen);
#include "TestCoarsen.moc"
