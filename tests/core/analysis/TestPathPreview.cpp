#include <QtTest>

#include <algorithm>
#include <cmath>

#include "AnalysisFixtures.h"
#include "pvgrid/analysis/PathPreview.h"

using namespace pvgrid;

namespace {

constexpr float kFree = 0.12f;
constexpr float kOccupied = 0.97f;

/// 40 x 40 x 1 cells of 0.1 m (centres 0.05 .. 3.95), all observed free.
DenseVolume freeRoom() {
  return DenseVolume::filled(test::makeLattice(40, 40, 1, 0.1, Eigen::Vector3d::Constant(0.05)),
                             kFree, false);
}

/// The free room with a wall two cells thick at x = 1.9 .. 2.1, from y = 0 to y = 2.5.
DenseVolume roomWithWall() {
  DenseVolume v = freeRoom();
  for (int i = 19; i <= 20; ++i)
    for (int j = 0; j <= 24; ++j)
      v.setObserved(i, j, 0, kOccupied);
  return v;
}

/// Number of path points whose cell is occupied.
int pointsInOccupiedCells(const DenseVolume& v, const PathPreview& path) {
  int n = 0;
  for (const Eigen::Vector3d& p : path.points) {
    const Eigen::Vector3i c = v.lattice.nearestCell(p);
    if (v.at(c.x(), c.y(), c.z()) > 0.5f)
      ++n;
  }
  return n;
}

Eigen::Vector3d at(double x, double y) {
  return {x, y, 0.05};
}

}  // namespace

class TestPathPreview : public QObject {
  Q_OBJECT
 private slots:
  void reachesGoalInFreeSpaceAlongAStraightLine() {
    const DenseVolume v = freeRoom();
    const Eigen::Vector3d start = at(0.5, 0.5), goal = at(3.5, 3.0);
    const PathPreview path = previewPath(v, start, goal);
    QVERIFY2(path.reached, path.reason.c_str());
    QCOMPARE(path.stop, PathStop::Reached);
    QVERIFY(path.goal_distance <= 0.1 + 1e-12);
    const double d = (goal - start).norm();
    QVERIFY(path.length <= d && path.length >= d - 0.1);
    const Eigen::Vector3d dir = (goal - start).normalized();
    for (const Eigen::Vector3d& p : path.points)  // on the segment: the field is flat
      QVERIFY(((p - start) - (p - start).dot(dir) * dir).norm() < 1e-9);
  }
  void goesAroundTheEndOfAWall() {
    const DenseVolume v = roomWithWall();
    // The goal lies beyond the wall's end (y > 2.5), so the pull keeps a component along the
    // face all the way; with a goal at y < 2.5 the path would stop where the pull turns normal
    // to the face, a true local minimum of U.
    const Eigen::Vector3d start = at(1.0, 0.8), goal = at(3.0, 3.2);
    const PathPreview path = previewPath(v, start, goal);
    qInfo("around the wall: %zu points, length %.3f m (straight %.3f m)", path.points.size(),
          path.length, (goal - start).norm());
    QVERIFY2(path.reached, path.reason.c_str());
    QCOMPARE(pointsInOccupiedCells(v, path), 0);
    // It slid along the wall face and passed above its end (y = 2.5).
    double max_y = 0.0;
    for (const Eigen::Vector3d& p : path.points)
      max_y = std::max(max_y, p.y());
    QVERIFY(max_y > 2.5);
    QVERIFY(path.length > (goal - start).norm() + 0.5);
  }
  void facingAWallHeadOnIsReportedNotReached() {
    const DenseVolume v = roomWithWall();
    const PathPreview path = previewPath(v, at(1.0, 1.25), at(3.0, 1.25));
    qInfo("head-on: %s", path.reason.c_str());
    QVERIFY(!path.reached);
    QVERIFY2(path.stop == PathStop::LocalMinimum || path.stop == PathStop::Blocked,
             path.reason.c_str());
    QVERIFY(!path.reason.empty());
    QCOMPARE(pointsInOccupiedCells(v, path), 0);
    // Stuck in front of the wall, inside the one-cell band where the field pushes back.
    QVERIFY(path.points.back().x() > 1.7 && path.points.back().x() < 1.9);
    QVERIFY(std::abs(path.points.back().y() - 1.25) < 1e-9);
  }
  void startInAnOccupiedCellIsInvalid() {
    const DenseVolume v = roomWithWall();
    const PathPreview path = previewPath(v, at(2.0, 1.0), at(3.0, 3.0));
    QCOMPARE(path.stop, PathStop::InvalidStart);
    QVERIFY(!path.reached);
    QCOMPARE(path.points.size(), std::size_t(1));
  }
  void maskedUnknownCellsAreNotEntered() {
    DenseVolume v = freeRoom();
    for (int j = 0; j < 40; ++j)
      v.unknown[v.lattice.index(20, j, 0)] = 1;  // an unknown column across the room
    PathPreviewOptions o;
    o.unknown = UnknownHandling::Masked;
    const PathPreview masked = previewPath(v, at(1.0, 1.0), at(3.0, 1.0), o);
    QCOMPARE(masked.stop, PathStop::Blocked);
    QVERIFY(masked.points.back().x() > 1.9 && masked.points.back().x() < 2.0);  // cell 19
    // As prior the column is p = 0.5: not occupied, but a bump whose slope (0.5 - 0.12) / 0.2
    // = 1.9 per metre stops a goal pull of 1; a pull of 3 crosses it.
    o.unknown = UnknownHandling::AsPrior;
    QCOMPARE(previewPath(v, at(1.0, 1.0), at(3.0, 1.0), o).stop, PathStop::LocalMinimum);
    o.w_goal = 3.0;
    const PathPreview prior = previewPath(v, at(1.0, 1.0), at(3.0, 1.0), o);
    QVERIFY2(prior.reached, prior.reason.c_str());
  }
};

int runTestPathPreview(int argc, char** argv) {
  TestPathPreview t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestPathPreview.moc"
