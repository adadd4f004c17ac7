#include <QtTest>

#include <cmath>

#include "AnalysisFixtures.h"
#include "pvgrid/analysis/Ceiling.h"
#include "pvgrid/analysis/Histogram.h"
#include "pvgrid/analysis/Threshold.h"

using namespace pvgrid;

namespace {

/// Brute force over every key of the bounds: observed cells with p in [lo, hi], unknown cells.
void bruteForce(const VoxelGrid& grid, double lo, double hi, std::size_t& observed,
                std::size_t& unknown) {
  observed = unknown = 0;
  const CellBox b = grid.bounds();
  for (int z = b.min.z; z <= b.max.z; ++z)
    for (int y = b.min.y; y <= b.max.y; ++y)
      for (int x = b.min.x; x <= b.max.x; ++x) {
        const CellView c = grid.cell(VoxelKey{x, y, z});
        if (!c.observed) {
          ++unknown;
          continue;
        }
        const double p = grid.probability(VoxelKey{x, y, z});
        if (p >= lo && p <= hi)
          ++observed;
      }
}

}  // namespace

class TestSelection : public QObject {
  Q_OBJECT
 private slots:
  void ceilingIsTheTopLargeLayerOfARoomAndNothingOutdoors() {
    OccupancyOptions o;
    o.resolution = 0.1;
    const float occupied = 2.0f;
    // A room 4 x 3 m, 2.5 m high: floor at z index 0, ceiling at 24, walls in between, and a
    // lamp hanging 2 layers above the ceiling's layer (stray cells above the ceiling).
    VoxelGrid room(o);
    for (int x = 0; x < 40; ++x) {
      for (int y = 0; y < 30; ++y) {
        room.setLogOdds({x, y, 0}, occupied);
        room.setLogOdds({x, y, 24}, occupied);
      }
    }
    for (int z = 1; z < 24; ++z) {
      for (int x = 0; x < 40; ++x) {
        room.setLogOdds({x, 0, z}, occupied);
        room.setLogOdds({x, 29, z}, occupied);
      }
    }
    room.setLogOdds({20, 15, 26}, occupied);
    room.setLogOdds({5, 5, 40}, -1.0f);  // free space above changes nothing
    const std::optional<double> cut = ceilingCut(room);
    QVERIFY(cut.has_value());
    QCOMPARE(*cut, room.centerOf({0, 0, 24}).z() - 4 * 0.1);
    CeilingOptions two;
    two.layers = 2;
    QCOMPARE(*ceilingCut(room, two), room.centerOf({0, 0, 24}).z() - 2 * 0.1);

    // Outdoors: a ground plane, a building's walls and a few stray cells high up: no ceiling,
    // nothing hidden (the old rule cut 4 layers below the highest stray cell).
    VoxelGrid outdoors(o);
    for (int x = 0; x < 100; ++x)
      for (int y = 0; y < 100; ++y)
        outdoors.setLogOdds({x, y, 0}, occupied);
    for (int z = 1; z < 60; ++z)
      for (int x = 10; x < 40; ++x)
        outdoors.setLogOdds({x, 10, z}, occupied);
    outdoors.setLogOdds({50, 50, 94}, occupied);
    QVERIFY(!ceilingCut(outdoors).has_value());
    QVERIFY(!ceilingCut(VoxelGrid(o)).has_value());
  }
  void thresholdCountsEqualABruteForceCount() {
    const VoxelGrid grid = test::randomGrid(9, 1500, {-10, -7, -3}, {12, 9, 8});
    for (const auto& range : {std::pair<double, double>(0.3, 0.8), {0.5, 1.0}, {0.0, 0.2}}) {
      ThresholdOptions o;
      o.p_min = range.first;
      o.p_max = range.second;
      const ThresholdSelection s = selectByProbability(grid, o);
      std::size_t observed = 0, unknown = 0;
      bruteForce(grid, o.p_min, o.p_max, observed, unknown);
      QCOMPARE(s.observed_count, observed);
      QCOMPARE(s.unknown_count, std::size_t(0));
      QCOMPARE(s.size(), observed);
      QCOMPARE(s.centers.size(), observed);
      for (std::size_t n = 0; n < s.size(); ++n) {
        QVERIFY(s.probabilities[n] >= o.p_min - 1e-7 && s.probabilities[n] <= o.p_max + 1e-7);
        QVERIFY(s.centers[n].isApprox(grid.centerOf(s.keys[n])));
      }
    }
  }
  void unknownCellsJoinOnlyWhenAskedAndTheRangeHoldsThePrior() {
    const VoxelGrid grid = test::randomGrid(4, 300, {0, 0, 0}, {9, 9, 9});
    ThresholdOptions o;
    o.p_min = 0.4;
    o.p_max = 0.6;
    o.include_unknown = true;
    const ThresholdSelection s = selectByProbability(grid, o);
    std::size_t observed = 0, unknown = 0;
    bruteForce(grid, 0.4, 0.6, observed, unknown);
    QCOMPARE(s.observed_count, observed);
    QCOMPARE(s.unknown_count, unknown);
    QCOMPARE(double(unknown), grid.unknownCountInBounds());
    QCOMPARE(s.probabilities.back(), 0.5f);
    QCOMPARE(grid.cell(s.keys.back()).observed, false);
    o.p_min = 0.55;  // the prior is outside [0.55, 0.6]
    QCOMPARE(selectByProbability(grid, o).unknown_count, std::size_t(0));
  }
  void histogramBinsSumToTheObservedCount() {
    const VoxelGrid grid = test::randomGrid(13, 2000, {-8, -8, -8}, {8, 8, 8});
    const ProbabilityHistogram h = probabilityHistogram(grid);
    QCOMPARE(h.counts.size(), std::size_t(50));
    std::size_t sum = 0;
    for (std::size_t c : h.counts)
      sum += c;
    QCOMPARE(sum, grid.counts().observed());
    QCOMPARE(h.observed, sum);
    QCOMPARE(h.unknown_in_bounds, grid.unknownCountInBounds());
    QCOMPARE(h.binWidth(), 0.02);
  }
  void histogramPutsCellsInTheirBins() {
    VoxelGrid grid;
    grid.setLogOdds({0, 0, 0}, logOddsOf(0.71));  // bin 35 of 50
    grid.setLogOdds({1, 0, 0}, logOddsOf(0.71));
    grid.setLogOdds({3, 0, 0}, logOddsOf(0.27));   // bin 13
    grid.setLogOdds({3, 2, 0}, logOddsOf(0.965));  // bin 48
    HistogramOptions o;
    const ProbabilityHistogram h = probabilityHistogram(grid, o);
    QCOMPARE(h.counts[35], std::size_t(2));
    QCOMPARE(h.counts[13], std::size_t(1));
    QCOMPARE(h.counts[48], std::size_t(1));
    QCOMPARE(h.observed, std::size_t(4));
    QCOMPARE(h.unknown_in_bounds, 4.0 * 3.0 - 4.0);
    o.bins = 4;
    const ProbabilityHistogram q = probabilityHistogram(grid, o);
    QCOMPARE(q.counts, (std::vector<std::size_t>{0, 1, 2, 1}));
  }
};

int runTestSelection(int argc, char** argv) {
  TestSelection t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestSelection.moc"
