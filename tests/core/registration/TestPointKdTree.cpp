// The scan matcher's k-d tree (core/src/registration/PointKdTree.h) against brute force.

#include <QtTest>

#include <algorithm>
#include <random>

#include "../../../core/src/registration/PointKdTree.h"

using namespace pvgrid;

namespace {

std::vector<Eigen::Vector3f> randomPoints(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-2.0f, 2.0f);
  std::vector<Eigen::Vector3f> points(n);
  for (Eigen::Vector3f& p : points)
    p = Eigen::Vector3f(unit(rng), unit(rng), 0.1f * unit(rng));
  return points;
}

}  // namespace

class TestPointKdTree : public QObject {
  Q_OBJECT
 private slots:
  void nearestEqualsBruteForceWithinTheRadius() {
    const std::vector<Eigen::Vector3f> points = randomPoints(5000, 1);
    detail::PointKdTree tree;
    tree.build(points);
    QCOMPARE(tree.size(), points.size());
    int found = 0;
    for (const Eigen::Vector3f& q : randomPoints(500, 2)) {
      float best = 0.01f;
      int want = -1;
      for (std::size_t i = 0; i < points.size(); ++i) {
        const float d = (points[i] - q).squaredNorm();
        if (d < best) {
          best = d;
          want = static_cast<int>(i);
        }
      }
      float d = 0.0f;
      const int got = tree.nearest(q, 0.01f, d);
      QCOMPARE(got, want);
      if (want >= 0) {
        QCOMPARE(d, best);
        ++found;
      }
    }
    QVERIFY(found > 100);  // the radius holds neighbours for many queries, not for all
  }

  void nearestKAreTheKClosestInOrder() {
    const std::vector<Eigen::Vector3f> points = randomPoints(3000, 3);
    detail::PointKdTree tree;
    tree.build(points);
    std::vector<int> indices;
    std::vector<float> squared;
    for (const Eigen::Vector3f& q : randomPoints(100, 4)) {
      QCOMPARE(tree.nearestK(q, 15, indices, squared), 15);
      std::vector<float> all;
      for (const Eigen::Vector3f& p : points)
        all.push_back((p - q).squaredNorm());
      std::sort(all.begin(), all.end());
      for (int j = 0; j < 15; ++j) {
        QCOMPARE(squared[j], all[j]);
        QCOMPARE((points[static_cast<std::size_t>(indices[j])] - q).squaredNorm(), squared[j]);
      }
    }
  }

  void smallAndEmptyTreesAnswer() {
    detail::PointKdTree tree;
    tree.build({});
    float d = 0.0f;
    QCOMPARE(tree.nearest(Eigen::Vector3f::Zero(), 1.0f, d), -1);
    tree.build({Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)});
    std::vector<int> indices;
    std::vector<float> squared;
    QCOMPARE(tree.nearestK(Eigen::Vector3f(0.9f, 0, 0), 5, indices, squared), 2);
    QCOMPARE(indices[0], 0);
    QCOMPARE(indices[1], 1);
  }
};

QTEST_APPLESS_MAIN(TestPointKdTree)
#include "TestPointKdTree.moc"
