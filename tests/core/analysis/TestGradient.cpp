#include <QtTest>

#include <cmath>

#include "AnalysisFixtures.h"
#include "pvgrid/analysis/Gradient.h"
#include "pvgrid/analysis/GradientArrows.h"
#include "pvgrid/analysis/Streamline.h"

using namespace pvgrid;

namespace {

constexpr double kSlope = 0.8;  // probability per metre

/// p = 0.1 + kSlope * x on 10 x 6 x 5 cells of 0.1 m (p from 0.1 to 0.82).
DenseVolume rampVolume() {
  return test::analyticVolume(test::makeLattice(10, 6, 5, 0.1),
                              [](const Eigen::Vector3d& x) { return 0.1 + kSlope * x.x(); });
}

}  // namespace

class TestGradient : public QObject {
  Q_OBJECT
 private slots:
  void linearRampGivesItsSlopeEverywhere() {
    const GradientField f = computeGradient(rampVolume());
    const Lattice& l = f.lattice;
    // Float storage of p limits the match to about 1e-6 / h.
    for (int k = 0; k < l.dims.z(); ++k)
      for (int j = 0; j < l.dims.y(); ++j)
        for (int i = 0; i < l.dims.x(); ++i) {
          const std::size_t n = l.index(i, j, k);
          QVERIFY(std::abs(f.gradient[n].x() - kSlope) < 1e-5);
          QCOMPARE(f.gradient[n].y(), 0.0f);
          QCOMPARE(f.gradient[n].z(), 0.0f);
          QVERIFY(std::abs(f.magnitude[n] - kSlope) < 1e-5);
          QCOMPARE(f.valid[n], std::uint8_t(1));
        }
  }
  void quadraticRadialFieldGivesExactCentralDifferences() {
    // p = 0.1 + c |x - x0|^2: central differences are exact for quadratics, grad = 2 c (x - x0).
    const Eigen::Vector3d x0(0.45, 0.35, 0.25);
    const double c = 0.6;
    const DenseVolume v = test::analyticVolume(
        test::makeLattice(10, 8, 6, 0.1),
        [&](const Eigen::Vector3d& x) { return 0.1 + c * (x - x0).squaredNorm(); });
    const GradientField f = computeGradient(v);
    const Lattice& l = f.lattice;
    for (int k = 1; k < l.dims.z() - 1; ++k)
      for (int j = 1; j < l.dims.y() - 1; ++j)
        for (int i = 1; i < l.dims.x() - 1; ++i) {
          const Eigen::Vector3d expected = 2.0 * c * (l.position(i, j, k) - x0);
          const std::size_t n = l.index(i, j, k);
          QVERIFY((f.gradient[n].cast<double>() - expected).norm() < 2e-5);
          QVERIFY(std::abs(f.magnitude[n] - expected.norm()) < 2e-5);
          // Radial: grad p points away from the centre.
          if (expected.norm() > 0.1)
            QVERIFY(f.gradient[n].cast<double>().normalized().dot(expected.normalized()) > 0.9999);
        }
    // The border is one-sided: (p[1] - p[0]) / h = c (x0 + x1 - 2 x0c) along x at i = 0.
    const std::size_t n = l.index(0, 3, 2);
    const double x_0 = l.position(0, 3, 2).x(), x_1 = l.position(1, 3, 2).x();
    QVERIFY(std::abs(f.gradient[n].x() - c * (x_0 + x_1 - 2 * x0.x())) < 2e-5);
  }
  void maskedModeUsesKnownNeighboursOnly() {
    DenseVolume v = DenseVolume::filled(test::makeLattice(5, 3, 1, 0.1), 0.5f, true);
    // Row j = 1: p = 0.2, 0.4, ?, 0.8, 0.9 (cell 2 unknown).
    v.setObserved(0, 1, 0, 0.2f);
    v.setObserved(1, 1, 0, 0.4f);
    v.setObserved(3, 1, 0, 0.8f);
    v.setObserved(4, 1, 0, 0.9f);
    GradientOptions o;
    o.unknown = UnknownHandling::Masked;
    const GradientField m = computeGradient(v, o);
    const Lattice& l = m.lattice;
    QCOMPARE(m.valid[l.index(2, 1, 0)], std::uint8_t(0));
    QCOMPARE(m.gradient[l.index(2, 1, 0)], Eigen::Vector3f::Zero().eval());
    // Cell 1: only the left neighbour is known: (0.4 - 0.2) / 0.1.
    QVERIFY(std::abs(m.gradient[l.index(1, 1, 0)].x() - 2.0f) < 1e-5f);
    // Cell 3: only the right one: (0.9 - 0.8) / 0.1. No known y neighbours: component 0.
    QVERIFY(std::abs(m.gradient[l.index(3, 1, 0)].x() - 1.0f) < 1e-5f);
    QCOMPARE(m.gradient[l.index(3, 1, 0)].y(), 0.0f);
    QCOMPARE(m.valid[l.index(3, 1, 0)], std::uint8_t(1));
    // As prior: cell 1 is central with the 0.5 of cell 2: (0.5 - 0.2) / 0.2; the unknown rows
    // at 0.5 give y components too.
    const GradientField a = computeGradient(v);
    QVERIFY(std::abs(a.gradient[l.index(1, 1, 0)].x() - 1.5f) < 1e-5f);
    QVERIFY(std::abs(a.gradient[l.index(2, 1, 0)].x() - 2.0f) < 1e-5f);
    QCOMPARE(a.valid[l.index(2, 1, 0)], std::uint8_t(1));
    QVERIFY(std::abs(a.gradient[l.index(0, 0, 0)].y() - (0.2f - 0.5f) / 0.1f) < 1e-5f);
  }
  void coarseSamplingTakesEveryNthCellAboveThreshold() {
    const GradientField f = computeGradient(rampVolume());
    ArrowOptions o;
    o.stride = 2;
    ArrowSamples a = sampleArrows(f, o);
    QCOMPARE(a.visited, std::size_t(5 * 3 * 3));
    QCOMPARE(a.size(), std::size_t(45));
    QVERIFY(std::abs(a.spacing - 2 * f.lattice.spacing) < 1e-12);
    QVERIFY(a.positions[1].isApprox(f.lattice.position(2, 0, 0)));
    QVERIFY((a.vectors[0] - Eigen::Vector3d(-kSlope, 0, 0)).norm() < 1e-5);  // -grad p
    QVERIFY(std::abs(a.magnitudes[0] - kSlope) < 1e-5);
    o.direction = FieldDirection::Ascent;
    QVERIFY((sampleArrows(f, o).vectors[0] - Eigen::Vector3d(kSlope, 0, 0)).norm() < 1e-5);
    o.target_spacing = 0.3;  // 3 cells of 0.1 m
    a = sampleArrows(f, o);
    QCOMPARE(a.stride, 3);
    QCOMPARE(a.size(), std::size_t(4 * 2 * 2));
    o.min_magnitude = kSlope + 0.01;
    QCOMPARE(sampleArrows(f, o).size(), std::size_t(0));
    QCOMPARE(sampleArrows(f, o).visited, std::size_t(16));
  }
  void strongestPickKeepsAThinSurfaceThatLatticePointsMiss() {
    // A one-cell wall at x = 4 in a 10 x 5 x 4 volume of free space (p 0.2); the wall's p is
    // 0.8, 0.97 in its row y = 4. Beside it (x = 3 and 5) |grad p| is (0.8 - 0.2) / 0.2 = 3 per
    // metre, 3.85 in row y = 4; the wall's own cells have only small y components (0.85 at
    // y = 3, 1.7 at y = 4) and the air none.
    Lattice lattice;
    lattice.dims = Eigen::Vector3i(10, 5, 4);
    lattice.spacing = 0.1;
    DenseVolume v = DenseVolume::filled(lattice, 0.2f, false);
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 5; ++j)
        v.probability[lattice.index(4, j, k)] = j == 4 ? 0.97f : 0.8f;
    const GradientField f = computeGradient(v);
    QVERIFY(std::abs(f.maxMagnitude() - 3.85) < 1e-4);
    const auto positionsOf = [&](const ArrowSamples& a) {
      std::vector<Eigen::Vector3i> cells;
      for (const Eigen::Vector3d& p : a.positions) {
        const Eigen::Vector3d c = lattice.fractionalIndex(p);
        cells.emplace_back(int(std::lround(c.x())), int(std::lround(c.y())),
                           int(std::lround(c.z())));
      }
      return cells;
    };
    ArrowOptions o;
    o.stride = 3;
    o.pick = ArrowPick::Strongest;
    // Blocks of 3: x 0-2, 3-5, 6-8, 9; y 0-2, 3-4; z 0-2, 3. Only the blocks x 3-5 hold
    // gradient; in the blocks y 3-4 the first cell kept, (3, 3, z) at 3, is weaker than
    // (3, 4, z) at 3.85, the strongest (the first of two equal ones).
    const ArrowSamples strongest = sampleArrows(f, o);
    QCOMPARE(strongest.visited, std::size_t(4 * 2 * 2));
    const std::vector<Eigen::Vector3i> expected = {{3, 0, 0}, {3, 4, 0}, {3, 0, 3}, {3, 4, 3}};
    QCOMPARE(positionsOf(strongest), expected);
    QVERIFY(std::abs(strongest.magnitudes[0] - 3.0) < 1e-4);
    QVERIFY(std::abs(strongest.magnitudes[1] - 3.85) < 1e-4);
    QVERIFY(std::abs(strongest.spacing - 0.3) < 1e-12);
    // At a stride of 4 the lattice points (x = 0, 4, 8) fall on the wall and into the air: no
    // arrow above 2 per metre; the strongest cells of the blocks x 0-3 and 4-7 lie beside it.
    o.stride = 4;
    o.min_magnitude = 2.0;
    o.pick = ArrowPick::LatticePoint;
    QCOMPARE(sampleArrows(f, o).size(), std::size_t(0));
    o.pick = ArrowPick::Strongest;
    const ArrowSamples wide = sampleArrows(f, o);
    const std::vector<Eigen::Vector3i> beside = {{3, 0, 0}, {5, 0, 0}, {3, 4, 0}, {5, 4, 0}};
    QCOMPARE(positionsOf(wide), beside);
    QVERIFY(wide.vectors[0].x() < 0.0 && wide.vectors[1].x() > 0.0);  // -grad p: off the wall
  }

  void streamlineInLinearFieldIsStraightAlongMinusGradient() {
    const GradientField f = computeGradient(rampVolume());
    const Eigen::Vector3d seed(0.72, 0.23, 0.21);
    for (StreamlineIntegrator integrator : {StreamlineIntegrator::Rk2, StreamlineIntegrator::Rk4}) {
      StreamlineOptions o;
      o.integrator = integrator;
      o.step_cells = 0.5;
      const Streamline s = traceStreamline(f, seed, o);
      QCOMPARE(s.stop, StreamlineStop::LeftVolume);
      // From x = 0.72 down to the lower face at -0.05 in steps of 0.05: 15 steps.
      QCOMPARE(s.points.size(), std::size_t(16));
      for (std::size_t n = 0; n < s.points.size(); ++n) {
        QVERIFY(std::abs(s.points[n].x() - (0.72 - 0.05 * n)) < 1e-9);
        QCOMPARE(s.points[n].y(), seed.y());
        QCOMPARE(s.points[n].z(), seed.z());
      }
      QVERIFY(std::abs(s.length - 0.75) < 1e-9);
    }
    StreamlineOptions up;
    up.direction = FieldDirection::Ascent;
    up.max_length = 0.12;
    const Streamline s = traceStreamline(f, seed, up);
    QCOMPARE(s.stop, StreamlineStop::MaxLength);
    QVERIFY(std::abs(s.points.back().x() - 0.84) < 1e-9);
    QVERIFY(std::abs(s.length - 0.12) < 1e-12);
  }
  void streamlineStopsInFlatFieldAndAtUnknown() {
    const DenseVolume flat = test::analyticVolume(test::makeLattice(6, 6, 6, 0.1),
                                                  [](const Eigen::Vector3d&) { return 0.12; });
    const Streamline s = traceStreamline(computeGradient(flat), Eigen::Vector3d(0.2, 0.2, 0.2));
    QCOMPARE(s.stop, StreamlineStop::SmallMagnitude);
    QCOMPARE(s.points.size(), std::size_t(1));
    DenseVolume ramp = rampVolume();
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 6; ++j)
        ramp.unknown[ramp.lattice.index(3, j, k)] = 1;  // an unknown wall at x = 0.3
    GradientOptions masked;
    masked.unknown = UnknownHandling::Masked;
    const Streamline t =
        traceStreamline(computeGradient(ramp, masked), Eigen::Vector3d(0.72, 0.2, 0.2));
    QCOMPARE(t.stop, StreamlineStop::Unknown);
    // The last point is the last one whose interpolation stencil avoids cell 3 (x >= 0.4).
    QVERIFY(std::abs(t.points.back().x() - 0.42) < 1e-9);
  }
};

int runTestGradient(int argc, char** argv) {
  TestGradient t;
  return QTest::qExec(&t, argc, argv);
}

#include "TestGradient.moc"
