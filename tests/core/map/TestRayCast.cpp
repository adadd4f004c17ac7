#include <QtTest>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include <octomap/OcTree.h>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "pvgrid/map/RayCast.h"

using namespace pvgrid;

namespace {

/// True when segment a -> b meets the box [lo, hi] (slab test).
bool segmentMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  double t0 = 0.0;
  double t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (std::abs(d) < 1e-300) {
      if (a[i] < lo[i] || a[i] > hi[i])
        return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d;
    double tb = (hi[i] - a[i]) / d;
    if (ta > tb)
      std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1)
      return false;
  }
  return true;
}

/// Cells whose box, grown by `margin` (negative: shrunk), the segment meets.
std::set<VoxelKey> bruteForceCells(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double res,
                                   double margin) {
  std::set<VoxelKey> cells;
  const VoxelKey ka = cellKeyOfPoint(a, res);
  const VoxelKey kb = cellKeyOfPoint(b, res);
  for (int z = std::min(ka.z, kb.z) - 1; z <= std::max(ka.z, kb.z) + 1; ++z) {
    for (int y = std::min(ka.y, kb.y) - 1; y <= std::max(ka.y, kb.y) + 1; ++y) {
      for (int x = std::min(ka.x, kb.x) - 1; x <= std::max(ka.x, kb.x) + 1; ++x) {
        const Eigen::Vector3d lo =
            Eigen::Vector3d(x, y, z) * res - Eigen::Vector3d::Constant(margin);
        const Eigen::Vector3d hi =
            Eigen::Vector3d(x + 1, y + 1, z + 1) * res + Eigen::Vector3d::Constant(margin);
        if (segmentMeetsBox(a.cast<double>(), b.cast<double>(), lo, hi))
          cells.insert({x, y, z});
      }
    }
  }
  return cells;
}

}  // namespace

class TestRayCast : public QObject {
  Q_OBJECT
 private slots:
  void axisAlignedRayExcludesEndCell() {
    std::vector<VoxelKey> keys;
    QVERIFY(computeRayKeys({0.05f, 0.05f, 0.05f}, {0.55f, 0.05f, 0.05f}, 0.1, keys));
    QCOMPARE(keys.size(), std::size_t(5));
    for (int i = 0; i < 5; ++i)
      QVERIFY(keys[i] == (VoxelKey{i, 0, 0}));
  }
  void sameCellGivesNoFreeCells() {
    std::vector<VoxelKey> keys;
    QVERIFY(computeRayKeys({0.01f, 0.01f, 0.01f}, {0.09f, 0.02f, 0.03f}, 0.1, keys));
    QVERIFY(keys.empty());
  }
  void roundingCanPassBesideTheEndCellForOneMoreCell() {
    // The DDA's accumulated tMax can let the walk pass beside the end cell: it then visits one
    // cell more than the Manhattan distance plus the origin's cell before the length rule stops
    // it (the casting loops' buffers carry slack for it). OctoMap's computeRayKeys does the same.
    const Eigen::Vector3f origin(-4.62182474f, 4.85338306f, -3.00173473f);
    const Eigen::Vector3f end(-13.0f, 1.10000002f, -6.20000029f);
    std::vector<VoxelKey> keys;
    QVERIFY(computeRayKeys(origin, end, 0.05, keys));
    const VoxelKey a = cellKeyOfPoint(origin, 0.05);
    const VoxelKey b = cellKeyOfPoint(end, 0.05);
    const std::size_t manhattan =
        std::size_t(std::abs(b.x - a.x) + std::abs(b.y - a.y) + std::abs(b.z - a.z));
    QCOMPARE(keys.size(), manhattan + 2);
    octomap::OcTree tree(0.05);
    octomap::KeyRay ray;
    QVERIFY(tree.computeRayKeys(octomap::point3d(origin.x(), origin.y(), origin.z()),
                                octomap::point3d(end.x(), end.y(), end.z()), ray));
    QCOMPARE(ray.size(), keys.size());
  }
  void negativeCoordinatesUseFloor() {
    QVERIFY(cellKeyOfPoint({-0.01f, -0.15f, 0.0f}, 0.1) == (VoxelKey{-1, -2, 0}));
    QVERIFY(cellKeyOfPoint({-0.11f, 0.099f, 0.15f}, 0.1) == (VoxelKey{-2, 0, 1}));
    // -0.1f is slightly below -0.1: floor(-1.0000000149) = -2, as in OctoMap.
    QVERIFY(cellKeyOfPoint({-0.1f, 0.0f, 0.0f}, 0.1) == (VoxelKey{-2, 0, 0}));
  }
  void randomRaysMatchBruteForceSegmentBoxTest() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
    const double res = 0.1;
    int rays = 0;
    for (int i = 0; i < 3000; ++i) {
      const Eigen::Vector3f a(coord(rng), coord(rng), coord(rng));
      const Eigen::Vector3f b(coord(rng), coord(rng), coord(rng));
      std::vector<VoxelKey> keys;
      QVERIFY(computeRayKeys(a, b, res, keys));
      const std::set<VoxelKey> dda(keys.begin(), keys.end());
      QCOMPARE(dda.size(), keys.size());  // no cell twice
      const VoxelKey end = cellKeyOfPoint(b, res);
      QVERIFY(dda.count(end) == 0);
      // Every DDA cell touches the segment (tolerance 1e-5 m for float rounding) ...
      const std::set<VoxelKey> outer = bruteForceCells(a, b, res, 1e-5);
      for (const VoxelKey& k : dda)
        QVERIFY(outer.count(k) == 1);
      // ... and every cell the segment clearly crosses is a DDA cell or the end cell.
      for (const VoxelKey& k : bruteForceCells(a, b, res, -1e-5)) {
        QVERIFY(dda.count(k) == 1 || k == end);
      }
      ++rays;
    }
    QCOMPARE(rays, 3000);
  }
  void randomRaysMatchOctomapComputeRayKeysExactly() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> coord(-20.0f, 20.0f);
    std::uniform_real_distribution<float> near(-0.3f, 0.3f);
    for (double res : {0.05, 0.1, 0.2}) {
      octomap::OcTree tree(res);
      octomap::KeyRay ray;
      std::size_t cells = 0;
      for (int i = 0; i < 4000; ++i) {
        // Half of the rays start on cell corners (like a scanner at the origin).
        const Eigen::Vector3f a =
            i % 2 ? Eigen::Vector3f(near(rng), near(rng), near(rng)) : Eigen::Vector3f::Zero();
        const Eigen::Vector3f b(coord(rng), coord(rng), coord(rng) * 0.2f);
        std::vector<VoxelKey> keys;
        QVERIFY(computeRayKeys(a, b, res, keys));
        QVERIFY(tree.computeRayKeys(octomap::point3d(a.x(), a.y(), a.z()),
                                    octomap::point3d(b.x(), b.y(), b.z()), ray));
        QCOMPARE(keys.size(), ray.size());
        std::size_t j = 0;
        for (auto it = ray.begin(); it != ray.end(); ++it, ++j) {
          QVERIFY(keys[j] == test::fromOctomapKey(*it));
        }
        cells += keys.size();
      }
      QVERIFY(cells > 100000);
    }
  }
};

PVGRID_MAP_SUITE(TestRayCast);
#include "TestRayCast.moc"
