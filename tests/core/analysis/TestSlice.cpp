#include <QtTest>

#include <cmath>

#include "AnalysisFixtures.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Sampling.h"
#include "pvgrid/analysis/Slice.h"

using namespace pvgrid;

namespace {

/// A grid with random cells in the key box [-6, 9] x [2, 13] x [-4, 3] at 0.1 m.
VoxelGrid sliceGridFixture() {
  return test::randomGrid(21, 900, {-6, 2, -4}, {9, 13, 3});
}

/// Trilinear interpolation written out with the eight corner cells of the grid.
double manualTrilinear(const VoxelGrid& grid, const Eigen::Vector3d& p) {
  const Eigen::Vector3d f = p / grid.resolution() - Eigen::Vector3d::Constant(0.5);
  const Eigen::Vector3d lo = f.array().floor();
  const Eigen::Vector3d t = f - lo;
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    const int a = c & 1, b = (c >> 1) & 1, d = (c >> 2) & 1;
    const double w = (a ? t.x() : 1 - t.x()) * (b ? t.y() : 1 - t.y()) * (d ? t.z() : 1 - t.z());
    const VoxelKey k{int(lo.x()) + a, int(lo.y()) + b, int(lo.z()) + d};
    sum += w * grid.probability(k);
  }
  return sum;
}

}  // namespace

class TestSlice : public QObject {
  Q_OBJECT
 private slots:
  void axisAlignedNormalsGiveTheObviousAxes() {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                          z = Eigen::Vector3d::UnitZ();
    PlaneBasis b = planeBasis(z);
    QVERIFY(b.u == x && b.v == y);
    b = planeBasis(-2.0 * z);
    QVERIFY(b.u == x && b.v == y && b.n == -z);
    b = planeBasis(x);
    QVERIFY(b.u == y && b.v == z);
    b = planeBasis(y);
    QVERIFY(b.u == x && b.v == z);
    b = planeBasis(Eigen::Vector3d(1, 2, 3));
    QVERIFY(std::abs(b.u.dot(b.v)) < 1e-12 && std::abs(b.u.dot(b.n)) < 1e-12);
    QVERIFY(std::abs(b.u.norm() - 1) < 1e-12 && std::abs(b.v.norm() - 1) < 1e-12);
    QVERIFY(b.u.dot(x) > 0 && b.v.dot(y) > 0);
    QVERIFY_EXCEPTION_THROWN(planeBasis(Eigen::Vector3d::Zero()), InvalidArgument);
  }
  void axisAlignedSlicesEqualTheDenseVolumesPlanes() {
    const VoxelGrid grid = sliceGridFixture();
    const DenseVolume v = exportObservedVolume(grid);
    const Lattice& l = v.lattice;
    int compared = 0, unknown = 0;
    for (int axis = 0; axis < 3; ++axis) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = 1.0;
      // Volume axes (a, b) of the image (u, v): z -> (x, y), x -> (y, z), y -> (x, z).
      const int ua = axis == 2 ? 0 : (axis == 0 ? 1 : 0);
      const int va = axis == 2 ? 1 : 2;
      for (int layer = 0; layer < l.dims[axis]; ++layer) {
        Eigen::Vector3i c(0, 0, 0);
        c[axis] = layer;
        SlicePlane plane;
        plane.point = l.position(c.x(), c.y(), c.z()) + Eigen::Vector3d(0.0123, -0.031, 0.017);
        plane.point[axis] = l.position(c.x(), c.y(), c.z())[axis];
        plane.normal = n;
        const SliceImage img = sliceGrid(grid, plane);
        QCOMPARE(img.width, l.dims[ua]);
        QCOMPARE(img.height, l.dims[va]);
        QVERIFY(img.origin.isApprox(l.position(c.x(), c.y(), c.z()), 1e-12));
        for (int j = 0; j < img.height; ++j)
          for (int i = 0; i < img.width; ++i) {
            Eigen::Vector3i cell = c;
            cell[ua] = i;
            cell[va] = j;
            const SlicePixel px = img.pixel(i, j);
            QCOMPARE(px.probability, v.at(cell.x(), cell.y(), cell.z()));
            QCOMPARE(px.unknown, v.isUnknown(cell.x(), cell.y(), cell.z()));
            ++compared;
            unknown += px.unknown ? 1 : 0;
          }
      }
    }
    QCOMPARE(compared, 3 * int(l.cellCount()));
    QVERIFY(unknown > 0 && unknown < compared);
  }
  void obliqueSliceSamplesAreTrilinearAtTheirPoints() {
    const VoxelGrid grid = sliceGridFixture();
    SlicePlane plane;
    plane.point = Eigen::Vector3d(0.13, 0.71, -0.07);
    plane.normal = Eigen::Vector3d(1.0, 2.0, 3.0);
    SliceOptions o;
    o.pixel_size = 0.037;
    const SliceImage img = sliceGrid(grid, plane, o);
    QVERIFY(img.width > 10 && img.height > 10);
    int observed = 0;
    for (int j = 0; j < img.height; ++j)
      for (int i = 0; i < img.width; ++i) {
        const Eigen::Vector3d p = img.pixelPosition(i, j);
        QVERIFY(std::abs((p - plane.point).dot(img.basis.n)) < 1e-9);  // on the plane
        const SlicePixel px = img.pixel(i, j);
        QVERIFY(std::abs(px.probability - manualTrilinear(grid, p)) < 1e-6);
        const ProbabilitySample s = sampleTrilinear(grid, p);
        QCOMPARE(px.unknown, s.unknown_weight >= 0.5);
        observed += px.unknown ? 0 : 1;
      }
    QVERIFY(observed > 0);
    // Neighbouring pixels are one pixel apart along u and v.
    QVERIFY(std::abs((img.pixelPosition(1, 0) - img.origin).norm() - 0.037) < 1e-12);
    QVERIFY(std::abs((img.pixelPosition(0, 1) - img.origin).dot(img.basis.v) - 0.037) < 1e-12);
  }
  void valueUnderAWorldPointIsItsPixel() {
    const VoxelGrid grid = sliceGridFixture();
    SlicePlane plane;
    plane.point = Eigen::Vector3d(0.2, 0.8, 0.0);
    plane.normal = Eigen::Vector3d(0.3, -0.2, 1.0);
    const SliceImage img = sliceGrid(grid, plane);
    const Eigen::Vector3d w =
        img.pixelPosition(5, 7) + 0.4 * img.basis.n + 0.3 * img.pixel_size * img.basis.u;
    const SlicePixel px = img.pixelAt(w);
    QVERIFY(px.inside);
    QCOMPARE(px.i, 5);
    QCOMPARE(px.j, 7);
    QCOMPARE(px.probability, img.probability[5 + img.width * 7]);
    QVERIFY(!img.pixelAt(img.pixelPosition(-3, 2)).inside);
  }
  void halfSizeGivesASquareAroundThePoint() {
    const VoxelGrid grid = sliceGridFixture();
    SlicePlane plane;
    plane.point = Eigen::Vector3d(0.25, 0.75, 0.05);
    SliceOptions o;
    o.half_size = 0.5;
    const SliceImage img = sliceGrid(grid, plane, o);
    QCOMPARE(img.width, 10);
    QCOMPARE(img.height, 10);
    // Centred: the middle of the image is the plane point.
    const Eigen::Vector3d mid = 0.5 * (img.pixelPosition(0, 0) + img.pixelPosition(9, 9));
    QVERIFY(mid.isApprox(plane.point, 1e-12));
    // A plane that misses the bounds gives an empty image.
    plane.point.z() = 50.0;
    QVERIFY(sliceGrid(grid, plane).isEmpty());
  }
};

int runTestSlice(int argc, char** argv) {
  TestSlice t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestSlice.moc"
