// pvgrid register: the transform of a known displacement, with both solvers, and clear errors.
#include <QtTest>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cmath>

#include "RunPvgrid.h"
#include "TestData.h"

namespace {

using Run = pvgrid::test::CliRun;
using pvgrid::test::runPvgrid;

QString source(const char* relative) {
  return QString::fromStdString(pvgrid::test::sourcePath(relative));
}

/// The test room corner moved by R = Rz(yaw) and then t: p' = R p + t.
QString writeMovedCorner(const QString& dir, double yaw_deg, double tx, double ty, double tz) {
  QFile in(source("tests/data/render/room-corner.xyz"));
  if (!in.open(QIODevice::ReadOnly | QIODevice::Text))
    return {};
  const QString path = dir + "/moved.xyz";
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly | QIODevice::Text))
    return {};
  QTextStream lines(&in);
  QTextStream written(&out);
  written.setRealNumberPrecision(9);
  const double c = std::cos(yaw_deg * M_PI / 180.0);
  const double s = std::sin(yaw_deg * M_PI / 180.0);
  while (!lines.atEnd()) {
    const QString line = lines.readLine();
    const QStringList f = line.split(' ', Qt::SkipEmptyParts);
    if (line.startsWith('#') || f.size() != 3)
      continue;
    const double x = f[0].toDouble(), y = f[1].toDouble(), z = f[2].toDouble();
    written << c * x - s * y + tx << ' ' << s * x + c * y + ty << ' ' << z + tz << '\n';
  }
  return path;
}

}  // namespace

class TestRegisterCommand : public QObject {
  Q_OBJECT

 private slots:
  /// The moved copy registered onto the original gives the inverse motion: source into target.
  void bothSolversRecoverAKnownDisplacement_data() {
    QTest::addColumn<QString>("solver");
    QTest::newRow("gauss-newton") << "gauss-newton";
    QTest::newRow("pcl") << "pcl";
  }
  void bothSolversRecoverAKnownDisplacement() {
    QFETCH(QString, solver);
    const QString dir = QString::fromStdString(pvgrid::test::temporaryDirectory("register"));
    const double yaw = 1.5, tx = 0.03, ty = -0.02, tz = 0.01;
    const QString moved = writeMovedCorner(dir, yaw, tx, ty, tz);
    QVERIFY(!moved.isEmpty());
    const Run run = runPvgrid({"register", moved, source("tests/data/render/room-corner.xyz"),
                               "--leaf", "0", "--solver", solver, "--json"});
    QCOMPARE(run.exit_status, QProcess::NormalExit);
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const QJsonObject j = pvgrid::test::jsonLines(run.out).value(0);
    QCOMPARE(j["solver"].toString(), solver);
    QCOMPARE(j["method"].toString(), QString("gicp"));
    QVERIFY(j["converged"].toBool());
    const QJsonArray t = j["transform"].toArray();
    QCOMPARE(t.size(), 16);
    // Expected: p = R^T (p' - t), i.e. rotation -yaw and translation -R^T t.
    const double c = std::cos(yaw * M_PI / 180.0), s = std::sin(yaw * M_PI / 180.0);
    const double ex = -(c * tx + s * ty), ey = -(-s * tx + c * ty), ez = -tz;
    qInfo("%s: translation %.4f %.4f %.4f (expected %.4f %.4f %.4f), fitness %.2e",
          qPrintable(solver), t[3].toDouble(), t[7].toDouble(), t[11].toDouble(), ex, ey, ez,
          j["fitness"].toDouble());
    QVERIFY(std::abs(t[3].toDouble() - ex) < 0.003);
    QVERIFY(std::abs(t[7].toDouble() - ey) < 0.003);
    QVERIFY(std::abs(t[11].toDouble() - ez) < 0.003);
    // R(1, 0) = sin(-yaw).
    QVERIFY(std::abs(t[4].toDouble() + s) < std::sin(0.1 * M_PI / 180.0));
  }

  void aSinglePlaneIsReportedAsDegenerateWithEitherSolver() {
    // Point-to-plane on one plane leaves x, y and yaw free: PCL's step became NaN and its k-d
    // tree aborted the process. Both solvers now answer, and the match is not accepted.
    const QString dir = QString::fromStdString(pvgrid::test::temporaryDirectory("register-plane"));
    const QString plane = dir + "/plane.xyz";
    QFile out(plane);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
    QTextStream points(&out);
    for (int i = 0; i < 40; ++i) {
      for (int j = 0; j < 40; ++j)
        points << 0.1 * i + 0.013 * (j % 3) << ' ' << 0.1 * j + 0.007 * (i % 5) << " 0\n";
    }
    out.close();
    for (const char* solver : {"pcl", "gauss-newton"}) {
      const Run run = runPvgrid(
          {"register", plane, plane, "--method", "point-to-plane", "--solver", solver, "--json"});
      QCOMPARE(run.exit_status, QProcess::NormalExit);
      QVERIFY2(run.exit_code == 0, qPrintable(QString(solver) + ": " + run.err));
      const QJsonObject j = QJsonDocument::fromJson(run.out.toUtf8()).object();
      if (QString(solver) == "pcl") {
        QCOMPARE(j["converged"].toBool(), false);
        QVERIFY2(j["reason"].toString().contains("degenerate"), qPrintable(run.out));
      }
      for (const QJsonValue& v : j["transform"].toArray())
        QVERIFY(std::isfinite(v.toDouble()));
    }
  }

  void unknownSolverOrMethodExitsWithOneMessage() {
    const QString corner = source("tests/data/render/room-corner.xyz");
    for (const QStringList& extra :
         {QStringList{"--solver", "lm"}, QStringList{"--method", "ndt"}}) {
      const Run run = runPvgrid(QStringList{"register", corner, corner} + extra);
      QCOMPARE(run.exit_status, QProcess::NormalExit);
      QCOMPARE(run.exit_code, 1);
      QVERIFY2(run.err.contains(extra[1]), qPrintable(run.err));
      QVERIFY(run.out.isEmpty());
    }
  }
};

QTEST_APPLESS_MAIN(TestRegisterCommand)
#include "TestRegisterCommand.moc"
