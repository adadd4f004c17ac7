// The matching targets a session keeps across steps (core/src/registration/StageTargets.h)
// against the targets made from scratch.

#include <QtTest>

#include <algorithm>
#include <random>

#include "../../../core/src/registration/SessionTarget.h"
#include "../../../core/src/registration/StageTargets.h"

using namespace pvgrid;

namespace {

/// `n` points of a room-like cloud (walls and floor with noise) seen from `centre`.
std::vector<Eigen::Vector3f> sweepPoints(std::size_t n, const Eigen::Vector3f& centre,
                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::normal_distribution<float> noise(0.0f, 0.005f);
  std::vector<Eigen::Vector3f> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(centre.x() + 2.5f * unit(rng), centre.y() + 2.5f * unit(rng),
                      1.0f + unit(rng));
    switch (i % 3) {
      case 0:
        p.z() = 0.0f;
        break;
      case 1:
        p.x() = 3.0f;
        break;
      default:
        p.y() = -3.0f;
        break;
    }
    points[i] = p + Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  }
  return points;
}

std::vector<Eigen::Vector3f> sorted(std::vector<Eigen::Vector3f> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return points;
}

}  // namespace

class TestStageTargets : public QObject {
  Q_OBJECT
 private slots:
  void keptTargetsEqualTheTargetsMadeFromScratchAfterEveryStep() {
    const std::vector<double> leaves = {0.05, 0.10, 0.20};
    detail::TargetAccumulator accumulator(0.02);
    std::size_t same_order = 0;
    for (unsigned step = 0; step < 6; ++step) {
      const Eigen::Vector3f centre(0.3f * step, -0.2f * step, 0.0f);
      accumulator.add(detail::voxelCentroids(sweepPoints(40000, centre, step + 1), 0.0));
      detail::StageTargets& stages = accumulator.stageTargets(leaves);
      std::vector<Eigen::Vector3f> finer = accumulator.cloud().points;
      for (std::size_t i = 0; i < leaves.size(); ++i) {
        const std::vector<Eigen::Vector3f> scratch = detail::voxelCentroids(finer, leaves[i]);
        const std::vector<Eigen::Vector3f>& kept = stages.points(i);
        QCOMPARE(kept.size(), scratch.size());
        // The same centroids, bit for bit; the order is the first-met one except where a
        // centroid moved into another voxel.
        QVERIFY(sorted(kept) == sorted(scratch));
        if (kept == scratch)
          ++same_order;
        finer = scratch;
      }
    }
    QVERIFY(same_order >= 3);
  }

  void clearingStartsTheTargetsAgain() {
    const std::vector<double> leaves = {0.05, 0.20};
    detail::TargetAccumulator accumulator(0.02);
    accumulator.add(sweepPoints(5000, Eigen::Vector3f::Zero(), 7));
    QVERIFY(!accumulator.stageTargets(leaves).points(0).empty());
    accumulator.clear();
    accumulator.add(sweepPoints(3000, Eigen::Vector3f(1.0f, 0.0f, 0.0f), 8));
    const std::vector<Eigen::Vector3f> scratch =
        detail::voxelCentroids(accumulator.cloud().points, 0.05);
    QVERIFY(accumulator.stageTargets(leaves).points(0) == scratch);
  }
};

QTEST_APPLESS_MAIN(TestStageTargets)
#include "TestStageTargets.moc"
