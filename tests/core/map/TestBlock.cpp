// The block's cell storage (core/src/map/Block.cpp): a palette of distinct log-odds with one byte
// per cell while a block holds at most 255 distinct values, one float per cell after that; the
// values read back are the stored floats bit for bit in both modes.

#include <QtTest>

#include <cstring>
#include <vector>

#include "MapTestMain.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;

namespace {

bool sameBits(float a, float b) {
  return std::memcmp(&a, &b, sizeof(float)) == 0;
}

/// A block of all 512 cells of block (0, 0, 0) holding values[offset].
VoxelGrid fullBlock(const std::vector<float>& values) {
  BlockMask all;
  for (int o = 0; o < kBlockCells; ++o)
    all.set(o);
  VoxelGrid grid;
  grid.setBlock(BlockKey{0, 0, 0}, all, values.data());
  return grid;
}

/// Distinct log-odds inside the default clamping bounds (about -2 .. 3.5).
float distinctValue(int i) {
  return -1.5f + 0.01f * static_cast<float>(i);
}

}  // namespace

class TestBlock : public QObject {
  Q_OBJECT
 private slots:
  void fewDistinctValuesAreStoredAsPaletteAndOneBytePerCell() {
    std::vector<float> values(kBlockCells);
    for (int o = 0; o < kBlockCells; ++o)
      values[o] = distinctValue(o % 3);
    const VoxelGrid grid = fullBlock(values);
    const Block& block = grid.blocks().front();
    QVERIFY(!block.storesRawValues());
    QCOMPARE(block.paletteSize(), 3);
    // 3 palette floats + 512 code bytes fit in 528 bytes (33 granules of 16 floats would be raw).
    QVERIFY(block.memoryBytes() <= sizeof(Block) + 3 * sizeof(float) + kBlockCells + 64);
    for (int o = 0; o < kBlockCells; ++o)
      QVERIFY(sameBits(block.logOdds(o), values[o]));
  }

  void moreThan255DistinctValuesSwitchToFloatsWithTheSameValues() {
    VoxelGrid grid;
    std::vector<float> expected(kBlockCells);
    // One cell at a time, so the switch happens in the middle of a filled block.
    for (int o = 0; o < 300; ++o) {
      expected[o] = distinctValue(o);
      grid.setLogOdds(cellKeyOf(BlockKey{0, 0, 0}, o), expected[o]);
      QCOMPARE(grid.blocks().front().storesRawValues(), o >= 255);
    }
    const Block& block = grid.blocks().front();
    QCOMPARE(block.observedCount(), 300);
    QCOMPARE(block.paletteSize(), 0);
    for (int o = 0; o < 300; ++o)
      QVERIFY2(sameBits(block.logOdds(o), expected[o]), qPrintable(QString::number(o)));
    // Updates after the switch keep working on floats.
    grid.setLogOdds(cellKeyOf(BlockKey{0, 0, 0}, 7), 0.25f);
    QVERIFY(sameBits(grid.blocks().front().logOdds(7), 0.25f));
    QVERIFY(sameBits(grid.blocks().front().logOdds(8), expected[8]));
  }

  void copyValuesReturnsOffsetOrderInBothModes() {
    std::vector<float> few(kBlockCells);
    std::vector<float> many(kBlockCells);
    for (int o = 0; o < kBlockCells; ++o) {
      few[o] = distinctValue(o % 5);
      many[o] = distinctValue(o % 400);
    }
    for (const std::vector<float>* values : {&few, &many}) {
      const VoxelGrid grid = fullBlock(*values);
      const Block& block = grid.blocks().front();
      QCOMPARE(block.storesRawValues(), values == &many);
      float copy[kBlockCells];
      block.copyValues(copy);
      QVERIFY(std::memcmp(copy, values->data(), sizeof copy) == 0);
      int rank = 0;
      block.forEachObserved([&](int offset, float l) {
        QCOMPARE(offset, rank);
        QVERIFY(sameBits(l, (*values)[offset]));
        QVERIFY(sameBits(block.valueAtRank(rank), l));
        ++rank;
      });
    }
  }
};

PVGRID_MAP_SUITE(TestBlock);
#include "TestBlock.moc"
