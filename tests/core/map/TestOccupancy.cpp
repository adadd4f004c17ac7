#include <QtTest>

#include <cmath>
#include <random>

#include <octomap/OcTree.h>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/RayCast.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

using namespace pvgrid;

namespace {

/// A cloud of single beams from `origin`.
Cloud beams(const Eigen::Vector3f& origin, std::initializer_list<Eigen::Vector3f> points,
            BeamKind kind = BeamKind::Hit) {
  Cloud c;
  for (const Eigen::Vector3f& p : points)
    c.add(p, origin, kind);
  return c;
}

/// OctoMap's cut of a ray at `length` (float direction, normalised by its double norm).
Eigen::Vector3f octomapCut(const Eigen::Vector3f& from, const Eigen::Vector3f& to, double length) {
  Eigen::Vector3f dir = to - from;
  const float sq = dir.x() * dir.x() + dir.y() * dir.y() + dir.z() * dir.z();
  const float n = static_cast<float>(std::sqrt(static_cast<double>(sq)));
  dir.x() /= n;
  dir.y() /= n;
  dir.z() /= n;
  const float l = static_cast<float>(length);
  return Eigen::Vector3f(from.x() + dir.x() * l, from.y() + dir.y() * l, from.z() + dir.z() * l);
}

OccupancyOptions at(double resolution) {
  OccupancyOptions o;
  o.resolution = resolution;
  return o;
}

/// One sweep as OctoMap's insertPointCloud marks it, beam by beam from each beam's own origin
/// (no-return beams cut at `o.no_return_free_length`): the union of the rays' keys less the
/// hits, the hits, and the number of ray keys (pvgrid's ray_steps).
struct OctomapSweep {
  octomap::KeySet free_keys;
  octomap::KeySet hit_keys;
  std::size_t ray_keys = 0;
};

OctomapSweep octomapSweep(const Cloud& c, const OccupancyOptions& o) {
  octomap::OcTree tree(o.resolution);
  OctomapSweep sweep;
  octomap::KeyRay ray;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3f& a = c.origins[i];
    const Eigen::Vector3f b = c.kinds[i] == BeamKind::NoReturn
                                  ? octomapCut(a, c.points[i], o.no_return_free_length)
                                  : c.points[i];
    const octomap::point3d from(a.x(), a.y(), a.z());
    const octomap::point3d to(b.x(), b.y(), b.z());
    if (!tree.computeRayKeys(from, to, ray))
      continue;
    sweep.ray_keys += ray.size();
    sweep.free_keys.insert(ray.begin(), ray.end());
    if (c.kinds[i] == BeamKind::Hit)
      sweep.hit_keys.insert(tree.coordToKey(to));
  }
  for (const octomap::OcTreeKey& k : sweep.hit_keys)
    sweep.free_keys.erase(k);
  return sweep;
}

/// Integrates `c` with 1 and 2 threads and checks the grid holds exactly OctoMap's cells of the
/// sweep (octomapSweep) and its ray_steps are OctoMap's ray keys.
void checkSweepAgainstOctomap(const Cloud& c, OccupancyOptions o) {
  const OctomapSweep expected = octomapSweep(c, o);
  for (const int threads : {1, 2}) {
    o.threads = threads;
    VoxelGrid grid(o);
    QCOMPARE(grid.integrate(c, 0).ray_steps, expected.ray_keys);
    const CellCounts counts = grid.counts();
    QCOMPARE(counts.occupied, expected.hit_keys.size());
    QCOMPARE(counts.free, expected.free_keys.size());
    for (const octomap::OcTreeKey& k : expected.hit_keys)
      QCOMPARE(grid.state(test::fromOctomapKey(k)), CellState::Occupied);
    for (const octomap::OcTreeKey& k : expected.free_keys)
      QCOMPARE(grid.state(test::fromOctomapKey(k)), CellState::Free);
  }
}

}  // namespace

class TestOccupancy : public QObject {
  Q_OBJECT
 private slots:
  void defaultsAreOctomapsAndValid() {
    const OccupancyOptions o;
    o.validate();
    const octomap::OcTree tree(0.1);
    QCOMPARE(logOddsOf(o.prob_hit), tree.getProbHitLog());
    QCOMPARE(logOddsOf(o.prob_miss), tree.getProbMissLog());
    QCOMPARE(logOddsOf(o.clamp_min), tree.getClampingThresMinLog());
    QCOMPARE(logOddsOf(o.clamp_max), tree.getClampingThresMaxLog());
    QVERIFY(std::abs(logOddsOf(0.7) - 0.8473f) < 1e-4f);
    QVERIFY(std::abs(logOddsOf(0.4) + 0.4055f) < 1e-4f);
  }
  void invalidOptionsThrow() {
    OccupancyOptions o;
    o.resolution = 0.005;
    QVERIFY_EXCEPTION_THROWN(o.validate(), InvalidArgument);
    o = {};
    o.prob_hit = 0.4;
    QVERIFY_EXCEPTION_THROWN(VoxelGrid{o}, InvalidArgument);
    o = {};
    o.max_range = 0.0;
    QVERIFY_EXCEPTION_THROWN(o.validate(), InvalidArgument);
    o = {};
    o.threads = -1;
    QVERIFY_EXCEPTION_THROWN(o.validate(), InvalidArgument);
  }
  void relaxedLogitUsesTau() {
    QCOMPARE(probabilityOf(0.0, 1.0), 0.5);
    QVERIFY(std::abs(probabilityOf(0.8473, 1.0) - 0.7) < 1e-4);
    QVERIFY(std::abs(probabilityOf(0.8473, 2.0) - 1.0 / (1.0 + std::exp(-0.8473 / 2.0))) < 1e-12);
  }
  void cellBoundariesMatchOctomapCoordToKey() {
    const VoxelGrid grid(at(0.05));
    const octomap::OcTree tree(0.05);
    for (double x : {-1.0, -0.05, -0.0499999, -1e-9, 0.0, 0.05, 0.1, 0.15, 3.3, -7.35}) {
      const Eigen::Vector3d p(x, -x, 0.5 * x);
      const octomap::OcTreeKey k =
          tree.coordToKey(octomap::point3d(float(p.x()), float(p.y()), float(p.z())));
      QVERIFY(grid.keyOf(p.cast<float>().cast<double>()) == test::fromOctomapKey(k));
    }
  }
  void unknownIsDistinctFromObservedAtOneHalf() {
    VoxelGrid grid(at(0.1));
    const VoxelKey k{3, -4, 5};
    QCOMPARE(grid.state(k), CellState::Unknown);
    QCOMPARE(grid.probability(k), 0.5);
    QVERIFY(!grid.cell(k).observed);
    grid.setLogOdds(k, 0.0f);
    QVERIFY(grid.cell(k).observed);
    QCOMPARE(grid.probability(k), 0.5);
    QCOMPARE(grid.state(k), CellState::Free);  // occupied needs p > threshold
    QCOMPARE(grid.counts().observed(), std::size_t(1));
    QCOMPARE(grid.state(VoxelKey{3, -4, 6}), CellState::Unknown);
  }
  void oneBeamGivesFreeCellsAndOneHit() {
    VoxelGrid grid(at(0.1));
    const IntegrationStats s =
        grid.integrate(beams({0.05f, 0.05f, 0.05f}, {{1.05f, 0.05f, 0.05f}}), 0);
    QCOMPARE(s.ray_steps, std::size_t(10));
    QCOMPARE(grid.counts().occupied, std::size_t(1));
    QCOMPARE(grid.counts().free, std::size_t(10));
    QCOMPARE(grid.cell(VoxelKey{10, 0, 0}).log_odds, logOddsOf(0.7));
    QCOMPARE(grid.cell(VoxelKey{4, 0, 0}).log_odds, logOddsOf(0.4));
    QVERIFY(std::abs(grid.probability(Eigen::Vector3d(1.05, 0.05, 0.05)) - 0.7) < 1e-6);
    const CellBox box = grid.bounds();
    QVERIFY(box.min == (VoxelKey{0, 0, 0}));
    QVERIFY(box.max == (VoxelKey{10, 0, 0}));
    QCOMPARE(grid.cellsInProbabilityRange(0.6, 1.0).size(), std::size_t(1));
  }
  void cellBoxIsEmptyWhenAnyAxisIsInverted() {
    QVERIFY(CellBox().isEmpty());
    QCOMPARE(CellBox().volumeCells(), 0.0);
    CellBox box;
    box.min = {0, 0, 0};
    box.max = {3, 1, 0};
    QVERIFY(!box.isEmpty());
    QCOMPARE(box.volumeCells(), 8.0);
    box.max.y = -1;  // x fine, y inverted
    QVERIFY(box.isEmpty());
    QCOMPARE(box.volumeCells(), 0.0);
    box.max.y = 1;
    box.min.z = 2;  // z inverted
    QVERIFY(box.isEmpty());
  }
  void hitWinsOverMissInOneSweep() {
    VoxelGrid grid(at(0.1));
    // The second beam ends in cell 5, which the first beam crosses.
    grid.integrate(beams({0.05f, 0.05f, 0.05f}, {{1.05f, 0.05f, 0.05f}, {0.55f, 0.05f, 0.05f}}), 0);
    QCOMPARE(grid.cell(VoxelKey{5, 0, 0}).log_odds, logOddsOf(0.7));
    QCOMPARE(grid.counts().occupied, std::size_t(2));
  }
  void eachCellUpdatedOncePerSweep() {
    VoxelGrid grid(at(0.1));
    Cloud c;
    for (int i = 0; i < 50; ++i)
      c.add({1.05f, 0.05f + 0.001f * i, 0.05f}, {0.05f, 0.05f, 0.05f}, BeamKind::Hit);
    grid.integrate(c, 0);
    QCOMPARE(grid.cell(VoxelKey{10, 0, 0}).log_odds, logOddsOf(0.7));
    QCOMPARE(grid.cell(VoxelKey{3, 0, 0}).log_odds, logOddsOf(0.4));
  }
  void clampingMatchesOctomapOverManySweeps() {
    OccupancyOptions o = at(0.1);
    VoxelGrid grid(o);
    octomap::OcTree tree(0.1);
    const Cloud c = beams({0.05f, 0.05f, 0.05f}, {{0.75f, 0.05f, 0.05f}});
    for (int sweep = 0; sweep < 12; ++sweep) {
      grid.integrate(c, sweep);
      tree.insertPointCloud(test::octomapHits(c), octomap::point3d(0.05f, 0.05f, 0.05f));
      const float hit = tree.search(octomap::point3d(0.75f, 0.05f, 0.05f))->getLogOdds();
      const float miss = tree.search(octomap::point3d(0.35f, 0.05f, 0.05f))->getLogOdds();
      QCOMPARE(grid.cell(Eigen::Vector3d(0.75, 0.05, 0.05)).log_odds, hit);
      QCOMPARE(grid.cell(Eigen::Vector3d(0.35, 0.05, 0.05)).log_odds, miss);
    }
    QCOMPARE(grid.cell(Eigen::Vector3d(0.75, 0.05, 0.05)).log_odds, logOddsOf(o.clamp_max));
    QCOMPARE(grid.cell(Eigen::Vector3d(0.35, 0.05, 0.05)).log_odds, logOddsOf(o.clamp_min));
    QVERIFY(std::abs(grid.probability(Eigen::Vector3d(0.75, 0.05, 0.05)) - 0.971) < 1e-6);
    QCOMPARE(grid.sweepCount(), 12);
  }
  void noReturnMarksFreeSpaceOnly() {
    OccupancyOptions o = at(0.1);
    o.no_return_free_length = 1.0;
    VoxelGrid grid(o);
    grid.integrate(beams({0.05f, 0.05f, 0.05f}, {{30.05f, 0.05f, 0.05f}}, BeamKind::NoReturn), 0);
    QCOMPARE(grid.counts().occupied, std::size_t(0));
    QCOMPARE(grid.counts().free, std::size_t(10));  // cells 0..9; the cut end (1.05 m) is not free
    o.no_return_free_length = 0.0;
    VoxelGrid none(o);
    none.integrate(beams({0.05f, 0.05f, 0.05f}, {{30.05f, 0.05f, 0.05f}}, BeamKind::NoReturn), 0);
    QCOMPARE(none.counts().observed(), std::size_t(0));
  }
  void maxRangeCutsRaysLikeOctomap() {
    OccupancyOptions o = at(0.1);
    o.max_range = 2.0;
    VoxelGrid grid(o);
    const Cloud c = beams({0.01f, 0.02f, 0.03f},
                          {{5.0f, 1.0f, 0.3f}, {1.0f, 0.5f, -0.2f}, {-3.0f, 2.5f, 1.0f}});
    grid.integrate(c, 0);
    octomap::OcTree tree(0.1);
    tree.insertPointCloud(test::octomapHits(c), octomap::point3d(0.01f, 0.02f, 0.03f), 2.0);
    const test::OctomapAgreement a = test::compareWithOctomap(grid, tree);
    QCOMPARE(a.pvgrid_occupied, std::size_t(1));
    QCOMPARE(a.octomap_occupied, a.pvgrid_occupied);
    QCOMPARE(a.octomap_free, a.pvgrid_free);
    QCOMPARE(a.same_log_odds, a.union_cells);
  }
  void randomRaysMatchOctomapCellByCell() {
    // Rays of every kind the casting loops treat apart, two sweeps from two origins: ending in
    // their origin's cell, short, running far out of the near-field cube (256 cells around
    // the first origin), parallel to an axis or to a plane, through negative coordinates, and
    // a chunk's worth and more (the DDA runs several rays at a time and refills its lanes).
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> range(0.0f, 1.0f);
    const auto sweepFrom = [&](const Eigen::Vector3f& origin) {
      Cloud c;
      for (int i = 0; i < 6000; ++i) {
        Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
        if (i % 7 == 0)
          d[i % 3] = 0.0f;  // in a plane of two axes
        if (i % 11 == 0)
          d = Eigen::Vector3f::Unit(i % 3) * (i % 2 ? 1.0f : -1.0f);  // along an axis
        if (d.norm() < 1e-3f)
          continue;
        d.normalize();
        const float u = range(rng);
        const float r = i % 5 == 0 ? 0.03f * u : (i % 5 == 1 ? 25.0f * u : 6.0f * u);
        c.add(origin + d * r, origin, BeamKind::Hit);
      }
      return c;
    };
    const Eigen::Vector3f first(-1.23f, 0.37f, 0.81f);
    const Eigen::Vector3f second(2.41f, -3.05f, -0.66f);
    const Cloud a = sweepFrom(first);
    const Cloud b = sweepFrom(second);
    // Full range, and cut at 8 m (the rays up to 25 m long are then traced to their cut end);
    // one, two and three threads (three shares of the sweep's chunks, one per thread).
    for (const double max_range : {-1.0, 8.0}) {
      for (const int threads : {1, 2, 3}) {
        OccupancyOptions o = at(0.05);
        o.threads = threads;
        o.max_range = max_range;
        VoxelGrid grid(o);
        grid.integrate(a, 0);
        grid.integrate(b, 1);
        octomap::OcTree tree(0.05);
        tree.insertPointCloud(test::octomapHits(a),
                              octomap::point3d(first.x(), first.y(), first.z()), max_range);
        tree.insertPointCloud(test::octomapHits(b),
                              octomap::point3d(second.x(), second.y(), second.z()), max_range);
        const test::OctomapAgreement agreement = test::compareWithOctomap(grid, tree);
        QVERIFY(agreement.union_cells > 100000);
        QCOMPARE(agreement.pvgrid_occupied, agreement.octomap_occupied);
        QCOMPARE(agreement.pvgrid_free, agreement.octomap_free);
        QCOMPARE(agreement.same_log_odds, agreement.union_cells);
      }
    }
  }
  void raysAcrossTheNearFieldCubeMatchOctomapRayKeys() {
    // One sweep whose beams start at three origins: the first (which places the near-field
    // cube of 256 cells, +-6.4 m at 5 cm, around itself), one near the cube's corner and one
    // outside the cube. Rays end in the last cell inside the cube or the first outside it,
    // along the axes both ways, at its corners, and in random directions across its faces; the
    // casting hands a ray on when it leaves the cube and starts a ray outside it apart. The
    // grid must hold exactly the union of OctoMap's ray keys as free and the end cells as
    // occupied (one update per cell per sweep, a hit winning).
    const Eigen::Vector3f inner(0.012f, 0.013f, 0.011f);
    const Eigen::Vector3f corner(6.38f, -6.37f, 6.36f);
    const Eigen::Vector3f outer(8.03f, 0.52f, 0.31f);
    Cloud c;
    for (int axis = 0; axis < 3; ++axis) {
      for (const float sign : {1.0f, -1.0f}) {
        for (const float r : {6.37f, 6.42f, 6.47f, 9.0f}) {
          Eigen::Vector3f p = inner + Eigen::Vector3f(0.003f, -0.002f, 0.004f);
          p[axis] = sign * r;
          c.add(p, inner, BeamKind::Hit);
        }
      }
    }
    for (const float x : {6.42f, -6.42f}) {
      for (const float y : {6.41f, -6.44f}) {
        for (const float z : {6.43f, -6.41f})
          c.add(Eigen::Vector3f(x, y, z), inner, BeamKind::Hit);
      }
    }
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> near_face(6.1f, 6.8f);
    std::uniform_real_distribution<float> across(0.5f, 12.0f);
    const auto randomBeams = [&](const Eigen::Vector3f& origin, int count, bool to_face) {
      for (int i = 0; i < count; ++i) {
        Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
        if (d.norm() < 1e-3f)
          continue;
        d.normalize();
        if (to_face) {
          // Scaled so that the largest coordinate lands near a face of the cube.
          const float m = d.cwiseAbs().maxCoeff();
          c.add(origin + d * (near_face(rng) / m), origin, BeamKind::Hit);
        } else {
          c.add(origin + d * across(rng), origin, i % 5 == 0 ? BeamKind::NoReturn : BeamKind::Hit);
        }
      }
    };
    randomBeams(inner, 3000, true);
    randomBeams(inner, 1000, false);
    randomBeams(corner, 1500, false);
    randomBeams(outer, 1500, false);

    OccupancyOptions o = at(0.05);
    o.no_return_free_length = 4.0;
    checkSweepAgainstOctomap(c, o);
  }
  void raysEndingOnAndBesideCellFacesMatchOctomapRayKeys() {
    // The near pass runs a ray without its end tests when the ray's end point lies clear of
    // its end cell's faces (CountedNearQueue): OctoMap's loop then reaches the end cell after
    // exactly as many steps as the cells lie apart. Ends on the faces, just within and just
    // beyond that margin (1e-3 of a cell and a few float ulps over the length), deep inside
    // cells, from origins on cell corners (as 3DTK scans have them) and off them, short and
    // across the cube, at 5 cm and 1 cm: OctoMap's keys and ray steps, whichever loop runs.
    const double in_cell[] = {0.0,    1e-7,         1e-5,       2e-4,       8e-4,   1e-3,
                              1.1e-3, 1.5e-3,       3e-3,       0.013,      0.5,    0.97,
                              0.997,  1.0 - 1.5e-3, 1.0 - 1e-3, 1.0 - 8e-4, 0.9999, 1.0 - 1e-7};
    constexpr int kOffsets = sizeof(in_cell) / sizeof(in_cell[0]);
    std::mt19937 rng(20261225);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (const double res : {0.05, 0.01}) {
      const Eigen::Vector3f origins[] = {
          Eigen::Vector3f::Zero(), Eigen::Vector3f(float(3 * res), float(-2 * res), float(res)),
          Eigen::Vector3f(float(0.37 * res), float(-0.81 * res), float(0.52 * res))};
      Cloud c;
      for (int i = 0; i < 9000; ++i) {
        const Eigen::Vector3f& origin = origins[i % 3];
        // Up to 120 cells out (the cube reaches 128 cells around the first origin), or up to 4.
        const double reach = (i % 4 == 0 ? 4.0 : 120.0) * res;
        Eigen::Vector3f end;
        for (int a = 0; a < 3; ++a) {
          const double cell = std::floor((origin[a] + unit(rng) * reach) / res);
          end[a] = float((cell + in_cell[rng() % kOffsets]) * res);
        }
        c.add(end, origin, BeamKind::Hit);
      }
      checkSweepAgainstOctomap(c, at(res));
      if (QTest::currentTestFailed())
        return;
    }
  }
  void raysOfZeroFloatLengthVisitNothing() {
    // Ends a few float steps apart around a cell border lie in two cells, but their squared
    // distance underflows to 0 in float: OctoMap's loop would never end. Such a ray visits
    // nothing (its end cell is still hit); enough of them to fill the lanes and the four-ray
    // start.
    const Eigen::Vector3f origin(0.0f, 1e-30f, 1e-30f);
    const Eigen::Vector3f end(0.0f, -1e-30f, 0.0f);
    std::vector<VoxelKey> keys;
    QVERIFY(computeRayKeys(origin, end, 0.05, keys));
    QVERIFY(keys.empty());
    Cloud c;
    for (int i = 0; i < 37; ++i)
      c.add(end, origin, BeamKind::Hit);
    for (const int threads : {1, 2}) {
      OccupancyOptions o = at(0.05);
      o.threads = threads;
      VoxelGrid grid(o);
      const IntegrationStats stats = grid.integrate(c, 0);
      QCOMPARE(stats.ray_steps, std::size_t(0));
      QCOMPARE(grid.counts().occupied, std::size_t(1));
      QCOMPARE(grid.counts().free, std::size_t(0));
      QCOMPARE(grid.state(VoxelKey{0, -1, 0}), CellState::Occupied);
    }
  }
  void gridsBuiltOneAfterAnotherGiveTheSameMap() {
    // A grid's casting scratch (the near-field bitmaps) is reused by the grids built after it;
    // a map built after other grids must equal the same map built first.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const auto sweep = [&](const Eigen::Vector3f& origin) {
      return test::randomSweep(origin, 4000, rng,
                               [&](std::mt19937& r) { return 3.0f + 4.0f * unit(r); });
    };
    const Cloud a = sweep({0.1f, 0.2f, 0.3f});
    const Cloud b = sweep({4.1f, -2.2f, 0.7f});
    for (const int threads : {1, 2}) {
      OccupancyOptions o = at(0.05);
      o.threads = threads;
      VoxelGrid first(o);
      first.integrate(a, 0);
      {
        VoxelGrid other(o);
        other.integrate(b, 0);
        other.integrate(a, 1);
      }
      VoxelGrid again(o);
      again.integrate(a, 0);
      QVERIFY(first.counts().observed() > 10000);
      QVERIFY(test::sameCells(first, again));
    }
  }
  void rayStepsAndSkippedBeamsMatchEachBeamsRayKeys() {
    // Every kind of beam the casting treats apart: hits within and beyond max_range (cut there,
    // no hit), no-return beams (free up to no_return_free_length), and hits whose end lies
    // outside the grid's index range (skipped at full range, cut with a max_range). ray_steps
    // must be the sum of the beams' ray keys (computeRayKeys, the one-ray loop), whichever loop
    // the integrator runs.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_real_distribution<float> range(0.0f, 20.0f);
    const Eigen::Vector3f origin(0.37f, -1.21f, 0.52f);
    Cloud c;
    std::size_t outside = 0;
    for (int i = 0; i < 5000; ++i) {
      Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
      if (d.norm() < 1e-3f)
        continue;
      d.normalize();
      if (i % 97 == 0) {
        c.add(origin + d * 1e9f, origin, BeamKind::Hit);  // beyond 2^30 cells of 5 cm
        ++outside;
      } else {
        c.add(origin + d * range(rng), origin, i % 4 == 0 ? BeamKind::NoReturn : BeamKind::Hit);
      }
    }
    for (const double max_range : {8.0, -1.0}) {
      OccupancyOptions o = at(0.05);
      o.max_range = max_range;
      o.no_return_free_length = 5.0;
      std::size_t expected_steps = 0;
      std::size_t expected_skipped = 0;
      std::vector<VoxelKey> keys;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Eigen::Vector3f& p = c.points[i];
        const Eigen::Vector3f diff = p - origin;
        const float sq = diff.x() * diff.x() + diff.y() * diff.y() + diff.z() * diff.z();
        const double r = std::sqrt(static_cast<double>(sq));
        Eigen::Vector3f end = p;
        if (c.kinds[i] == BeamKind::NoReturn)
          end = octomapCut(origin, p, o.no_return_free_length);
        else if (max_range > 0.0 && r > max_range)
          end = octomapCut(origin, p, max_range);
        if (computeRayKeys(origin, end, o.resolution, keys))
          expected_steps += keys.size();
        else
          ++expected_skipped;
      }
      QCOMPARE(expected_skipped, max_range > 0.0 ? std::size_t(0) : outside);
      for (const int threads : {1, 2}) {
        o.threads = threads;
        VoxelGrid grid(o);
        const IntegrationStats stats = grid.integrate(c, 0);
        QCOMPARE(stats.skipped_beams, expected_skipped);
        QCOMPARE(stats.ray_steps, expected_steps);
      }
    }
  }
  void memoryGrowsWithObservedCells() {
    VoxelGrid grid(at(0.1));
    const std::size_t empty = grid.memoryBytes();
    grid.integrate(beams({0.05f, 0.05f, 0.05f}, {{5.05f, 0.05f, 0.05f}}), 0);
    QVERIFY(grid.memoryBytes() > empty);
    QCOMPARE(grid.blockCount(), std::size_t(7));  // cells 0..50 along x: blocks 0..6
    grid.clear();
    QCOMPARE(grid.counts().observed(), std::size_t(0));
  }
};

PVGRID_MAP_SUITE(TestOccupancy);
#include "TestOccupancy.moc"
