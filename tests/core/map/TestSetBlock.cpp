#include <QtTest>

#include <cstring>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;

namespace {

/// A mask of the given offsets.
BlockMask maskOf(std::initializer_list<int> offsets) {
  BlockMask m;
  for (int o : offsets)
    m.set(o);
  return m;
}

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

}  // namespace

class TestSetBlock : public QObject {
  Q_OBJECT
 private slots:
  void setBlockStoresValuesInOffsetOrder() {
    VoxelGrid grid;
    const BlockKey key{2, -3, 5};
    const float values[] = {0.5f, -0.25f, 1.5f, 0.125f};
    grid.setBlock(key, maskOf({0, 63, 64, 511}), values);
    QCOMPARE(grid.blockCount(), std::size_t(1));
    QCOMPARE(grid.cell(cellKeyOf(key, 0)).log_odds, 0.5f);
    QCOMPARE(grid.cell(cellKeyOf(key, 63)).log_odds, -0.25f);
    QCOMPARE(grid.cell(cellKeyOf(key, 64)).log_odds, 1.5f);
    QCOMPARE(grid.cell(cellKeyOf(key, 511)).log_odds, 0.125f);
    QVERIFY(!grid.cell(cellKeyOf(key, 1)).observed);
    QCOMPARE(grid.counts().observed(), std::size_t(4));
  }
  void setBlockClampsLikeSetLogOdds() {
    VoxelGrid a;
    VoxelGrid b;
    const BlockKey key{0, 0, 0};
    const float values[] = {100.0f, -100.0f};
    a.setBlock(key, maskOf({7, 300}), values);
    b.setLogOdds(cellKeyOf(key, 7), 100.0f);
    b.setLogOdds(cellKeyOf(key, 300), -100.0f);
    QVERIFY(test::sameCells(a, b));
    QCOMPARE(a.cell(cellKeyOf(key, 7)).log_odds, logOddsOf(a.options().clamp_max));
    QCOMPARE(a.cell(cellKeyOf(key, 300)).log_odds, logOddsOf(a.options().clamp_min));
  }
  void setBlockMergesIntoAnExistingBlock() {
    VoxelGrid grid;
    const BlockKey key{-1, -1, -1};
    const float first[] = {0.25f, 0.75f};
    grid.setBlock(key, maskOf({10, 20}), first);
    const float second[] = {-0.5f, 1.0f};
    grid.setBlock(key, maskOf({20, 30}), second);
    QCOMPARE(grid.blockCount(), std::size_t(1));
    QCOMPARE(grid.cell(cellKeyOf(key, 10)).log_odds, 0.25f);
    QCOMPARE(grid.cell(cellKeyOf(key, 20)).log_odds, -0.5f);
    QCOMPARE(grid.cell(cellKeyOf(key, 30)).log_odds, 1.0f);
    QCOMPARE(grid.counts().observed(), std::size_t(3));
  }
  void emptyMaskCreatesNoBlock() {
    VoxelGrid grid;
    grid.setBlock({1, 2, 3}, BlockMask{}, nullptr);
    QCOMPARE(grid.blockCount(), std::size_t(0));
  }
  void setBlockCopiesAWholeGridBitForBit() {
    Cloud cloud;
    for (int i = 0; i < 2000; ++i) {
      const float a = 0.0031f * i;
      cloud.add(Eigen::Vector3f(2.0f * std::cos(a), 1.5f * std::sin(a), 0.3f * std::sin(7 * a)),
                Eigen::Vector3f(0.01f, 0.02f, 0.03f), BeamKind::Hit);
    }
    OccupancyOptions o;
    o.resolution = 0.05;
    VoxelGrid built(o);
    built.integrate(cloud, 0);
    built.integrate(cloud, 1);
    VoxelGrid copy(o);
    for (const Block& block : built.blocks()) {
      float values[kBlockCells];
      block.copyValues(values);
      copy.setBlock(block.key(), block.observed(), values);
    }
    copy.setSweepCount(built.sweepCount());
    QVERIFY(test::sameCells(built, copy));
    QCOMPARE(copy.blockCount(), built.blockCount());
    QCOMPARE(copy.sweepCount(), 2);
    built.forEachCell(
        [&](const VoxelKey& key, float l) { QVERIFY(sameBits(copy.cell(key).log_odds, l)); });
  }
  void sweepCountIsSetAndNegativeIsRejected() {
    VoxelGrid grid;
    grid.setSweepCount(41);
    QCOMPARE(grid.sweepCount(), 41);
    grid.integrate(Cloud{}, 0);
    QCOMPARE(grid.sweepCount(), 42);
    QVERIFY_EXCEPTION_THROWN(grid.setSweepCount(-1), InvalidArgument);
  }
};

PVGRID_MAP_SUITE(TestSetBlock);
#include "TestSetBlock.moc"
