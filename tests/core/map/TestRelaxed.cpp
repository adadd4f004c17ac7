#include <QtTest>

#include <cmath>
#include <random>

#include "MapTestMain.h"
#include "MapTestSupport.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"
#include "pvgrid/sweep/SensorModel.h"

using namespace pvgrid;

namespace {

/// Gaussian mass of [lo, hi] for N(mean, sigma^2).
double mass(double lo, double hi, double mean, double sigma) {
  return 0.5 * (std::erf((hi - mean) / (std::sqrt(2.0) * sigma)) -
                std::erf((lo - mean) / (std::sqrt(2.0) * sigma)));
}

SensorModel sensorWithSigma(double sigma) {
  SensorModel s;
  s.sigma_near = sigma;
  s.sigma_far = sigma;
  return s;
}

}  // namespace

class TestRelaxed : public QObject {
  Q_OBJECT
 private slots:
  void hitIsSpreadAsGaussianCellMass() {
    OccupancyOptions o;
    o.resolution = 0.1;
    o.mode = OccupancyMode::Relaxed;
    VoxelGrid grid(o);
    Cloud c;
    // End point 2 cm before the boundary x = 1.0, in the middle of its cell in y and z.
    c.add({0.98f, 0.05f, 0.05f}, {0.05f, 0.05f, 0.05f}, BeamKind::Hit);
    const double sigma = 0.02;
    grid.integrate(c, 0, sensorWithSigma(sigma));
    const float l_hit = logOddsOf(o.prob_hit);
    const double wyz = mass(0.0, 0.1, 0.05, sigma) * mass(0.0, 0.1, 0.05, sigma);
    const double w_end = mass(0.9, 1.0, 0.98, sigma) * wyz;
    const double w_next = mass(1.0, 1.1, 0.98, sigma) * wyz;
    QVERIFY(std::abs(grid.cell(VoxelKey{9, 0, 0}).log_odds - w_end * l_hit) < 1e-5);
    QVERIFY(std::abs(grid.cell(VoxelKey{10, 0, 0}).log_odds - w_next * l_hit) < 1e-5);
    QVERIFY(w_next > 0.1);  // the neighbour beyond the boundary really receives part of the hit
  }
  void missesStopBeforeTheEndPoint() {
    OccupancyOptions o;
    o.resolution = 0.1;
    o.mode = OccupancyMode::Relaxed;
    o.free_stop_sigmas = 3.0;
    VoxelGrid grid(o);
    Cloud c;
    c.add({2.05f, 0.05f, 0.05f}, {0.05f, 0.05f, 0.05f}, BeamKind::Hit);
    grid.integrate(c, 0, sensorWithSigma(0.1));  // misses stop at 2.0 - 0.3 = 1.7 m from origin
    const float l_miss = logOddsOf(o.prob_miss);
    QCOMPARE(grid.cell(VoxelKey{16, 0, 0}).log_odds, l_miss);  // entered at 1.55 m: a miss
    // Cell 18 is entered at 1.75 m: no miss, only its share (about 0.009) of the hit.
    QVERIFY(grid.cell(VoxelKey{18, 0, 0}).log_odds > 0.0f);
    QVERIFY(grid.cell(VoxelKey{18, 0, 0}).log_odds < 0.02f * logOddsOf(o.prob_hit));
  }
  void poseSigmaWidensTheSpread() {
    OccupancyOptions o;
    o.resolution = 0.1;
    o.mode = OccupancyMode::Relaxed;
    VoxelGrid narrow(o);
    o.sigma_pose = 0.1;
    VoxelGrid wide(o);
    Cloud c;
    c.add({1.05f, 0.05f, 0.05f}, {0.05f, 0.05f, 0.05f}, BeamKind::Hit);
    narrow.integrate(c, 0, sensorWithSigma(0.01));
    wide.integrate(c, 0, sensorWithSigma(0.01));
    QVERIFY(wide.counts().observed() > narrow.counts().observed());
    QVERIFY(wide.cell(VoxelKey{10, 0, 0}).log_odds < narrow.cell(VoxelKey{10, 0, 0}).log_odds);
  }
  void anyThreadCountGivesTheSameGrid() {
    // Two sweeps of random beams, so that the threads' shares of a sweep mark many of the same
    // blocks (near the origins) and blocks only some of them mark: the spread hits' weights and
    // the misses must be combined into one update per cell whatever the split.
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const auto sweepFrom = [&](const Eigen::Vector3f& origin) {
      return test::randomSweep(origin, 40000, rng,
                               [&](std::mt19937& r) { return 0.5f + 4.0f * std::abs(unit(r)); });
    };
    const Cloud a = sweepFrom({0.31f, -0.42f, 0.17f});
    const Cloud b = sweepFrom({1.12f, 0.83f, -0.25f});
    OccupancyOptions o;
    o.resolution = 0.05;
    o.mode = OccupancyMode::Relaxed;
    o.sigma_pose = 0.02;
    std::vector<VoxelGrid> grids;
    for (const int threads : {1, 2, 3}) {
      o.threads = threads;
      grids.emplace_back(o);
      grids.back().integrate(a, 0, sensorWithSigma(0.03));
      grids.back().integrate(b, 1, sensorWithSigma(0.03));
    }
    QVERIFY(grids[0].counts().observed() > 100000);
    QVERIFY(test::sameCells(grids[0], grids[1]));
    QVERIFY(test::sameCells(grids[0], grids[2]));
  }
};

PVGRID_MAP_SUITE(TestRelaxed);
#include "TestRelaxed.moc"
