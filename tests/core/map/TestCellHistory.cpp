#include <QtTest>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <vector>

#include "MapTestMain.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/map/CellHistory.h"
#include "pvgrid/map/RayCast.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;

namespace {

/// The sample dataset's stops in the world frame (odometry poses), loaded once.
const std::vector<Cloud>& boxRoomClouds() {
  static const std::vector<Cloud> clouds = [] {
    const Dataset d = loadDataset(test::sourcePath("sample_data/box-room"));
    std::vector<Cloud> c;
    for (std::size_t k = 0; k < d.stops.size(); ++k)
      c.push_back(d.stopCloud(k).transformed(d.odometryPose(k)));
    return c;
  }();
  return clouds;
}

OccupancyOptions at(double resolution) {
  OccupancyOptions o;
  o.resolution = resolution;
  return o;
}

/// Every n-th observed cell of the grid (n >= 1), so a test checks a few hundred of them.
std::vector<VoxelKey> sampleCells(const VoxelGrid& grid, std::size_t wanted) {
  std::vector<VoxelKey> keys;
  grid.forEachCell([&](const VoxelKey& key, float) { keys.push_back(key); });
  const std::size_t step = std::max<std::size_t>(1, keys.size() / wanted);
  std::vector<VoxelKey> sample;
  for (std::size_t i = 0; i < keys.size(); i += step)
    sample.push_back(keys[i]);
  return sample;
}

/// Crisp integration replayed from a history: L += l_hit for a hitting stop, l_miss for a
/// crossing one, clamped after each stop; unobserved when no stop touched the cell.
CellView replay(const CellHistory& h, const OccupancyOptions& o) {
  CellView view;
  for (const StopCellEvidence& e : h.stops) {
    if (!e.hit && !e.crossed)
      continue;
    view.observed = true;
    view.log_odds += e.hit ? logOddsOf(o.prob_hit) : logOddsOf(o.prob_miss);
    view.log_odds =
        std::min(logOddsOf(o.clamp_max), std::max(logOddsOf(o.clamp_min), view.log_odds));
  }
  return view;
}

}  // namespace

class TestCellHistory : public QObject {
  Q_OBJECT
 private slots:
  void singleSweepOccupiedCellsAreHitAndFreeCellsOnlyCrossed() {
    const OccupancyOptions o = at(0.1);
    const std::vector<Cloud> one{boxRoomClouds().front()};
    VoxelGrid grid(o);
    grid.integrate(one.front(), 0);
    std::size_t occupied = 0;
    std::size_t free = 0;
    for (const VoxelKey& key : sampleCells(grid, 300)) {
      const CellHistory h = cellHistory(one, key, o);
      QCOMPARE(h.stops.size(), std::size_t(1));
      if (grid.state(key) == CellState::Occupied) {
        ++occupied;
        QVERIFY(h.stops[0].hit);
        QVERIFY(h.stops[0].hit_beams > 0);
      } else {
        ++free;
        QVERIFY(h.stops[0].crossed);
        QVERIFY(!h.stops[0].hit);
      }
    }
    QVERIFY(occupied > 10);
    QVERIFY(free > 10);
  }
  void historyReplaysTheGridsLogOddsBitForBit() {
    const OccupancyOptions o = at(0.1);
    VoxelGrid grid(o);
    for (std::size_t k = 0; k < boxRoomClouds().size(); ++k)
      grid.integrate(boxRoomClouds()[k], static_cast<int>(k));
    for (const VoxelKey& key : sampleCells(grid, 200)) {
      const CellHistory h = cellHistory(boxRoomClouds(), key, o);
      QCOMPARE(h.stops.size(), boxRoomClouds().size());
      const CellView c = grid.cell(key);
      if (grid.stateOfLogOdds(c.log_odds) == CellState::Occupied) {
        QVERIFY(h.hitStops() >= 1);
      } else {
        QVERIFY(h.crossingStops() >= 1);
      }
      const CellView r = replay(h, o);
      QVERIFY(r.observed);
      QVERIFY2(std::memcmp(&r.log_odds, &c.log_odds, sizeof(float)) == 0,
               qPrintable(QString("cell %1 %2 %3: grid %4, replay %5")
                              .arg(key.x)
                              .arg(key.y)
                              .arg(key.z)
                              .arg(c.log_odds)
                              .arg(r.log_odds)));
    }
  }
  void unknownCellsAreNeitherHitNorCrossed() {
    const OccupancyOptions o = at(0.1);
    VoxelGrid grid(o);
    for (std::size_t k = 0; k < boxRoomClouds().size(); ++k)
      grid.integrate(boxRoomClouds()[k], static_cast<int>(k));
    const CellBox box = grid.bounds();
    int unknown = 0;
    // Walk a diagonal of the bounds and outside them: every unknown cell must have no evidence.
    for (int i = -5; i < 200 && unknown < 40; ++i) {
      const VoxelKey key{box.min.x + i, box.min.y + i / 2, box.max.z + 3 - i / 4};
      if (grid.cell(key).observed)
        continue;
      ++unknown;
      const CellHistory h = cellHistory(boxRoomClouds(), key, o);
      QCOMPARE(h.hitStops(), std::size_t(0));
      QCOMPARE(h.crossingStops(), std::size_t(0));
    }
    QVERIFY(unknown > 0);
  }
  void maxRangeCutsHitsIntoMisses() {
    OccupancyOptions o = at(0.1);
    Cloud c;
    c.add(Eigen::Vector3f(2.05f, 0.05f, 0.05f), Eigen::Vector3f(0.05f, 0.05f, 0.05f),
          BeamKind::Hit);
    const std::vector<Cloud> clouds{c};
    const VoxelKey end{20, 0, 0};
    QVERIFY(cellHistory(clouds, end, o).stops[0].hit);
    o.max_range = 1.0;
    QVERIFY(!cellHistory(clouds, end, o).stops[0].hit);
    QVERIFY(cellHistory(clouds, VoxelKey{5, 0, 0}, o).stops[0].crossed);
    QVERIFY(!cellHistory(clouds, VoxelKey{15, 0, 0}, o).stops[0].crossed);
  }
  void aClickOnEightStopsAtFiveCentimetresTakesUnderASecond() {
    const OccupancyOptions o = at(0.05);
    const Cloud& first = boxRoomClouds().front();
    // A cell on a wall (an end point) and one in the middle of the room.
    std::size_t i = first.size() / 2;
    while (first.kinds[i] != BeamKind::Hit)
      ++i;
    const VoxelKey wall = cellKeyOfPoint(first.points[i], o.resolution);
    const VoxelKey middle =
        cellKeyOfPoint(first.origins.front() + Eigen::Vector3f(0.5f, 0, 0), o.resolution);
    const auto start = std::chrono::steady_clock::now();
    const CellHistory h = cellHistory(boxRoomClouds(), wall, o);
    const CellHistory m = cellHistory(boxRoomClouds(), middle, o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QVERIFY(h.stops[0].hit);
    QVERIFY(m.crossingStops() >= 1);
    QVERIFY2(seconds < 2.0, qPrintable(QString("two clicks took %1 s").arg(seconds)));
  }
  void datasetOverloadNeedsOnePosePerStop() {
    const Dataset d = loadDataset(test::sourcePath("sample_data/box-room"));
    std::vector<Pose> poses;
    for (std::size_t k = 0; k < d.stops.size(); ++k)
      poses.push_back(d.odometryPose(k));
    const Cloud& third = boxRoomClouds()[3];
    std::size_t i = 1000;
    while (third.kinds[i] != BeamKind::Hit)
      ++i;
    const VoxelKey key = cellKeyOfPoint(third.points[i], 0.1);
    const CellHistory from_dataset = cellHistory(d, poses, key, at(0.1));
    const CellHistory from_clouds = cellHistory(boxRoomClouds(), key, at(0.1));
    QCOMPARE(from_dataset.hitStops(), from_clouds.hitStops());
    QCOMPARE(from_dataset.crossingStops(), from_clouds.crossingStops());
    QVERIFY(from_dataset.stops[3].hit);
    poses.pop_back();
    QVERIFY_EXCEPTION_THROWN(cellHistory(d, poses, key, at(0.1)), InvalidArgument);
  }
};

PVGRID_MAP_SUITE(TestCellHistory);
#include "TestCellHistory.moc"
