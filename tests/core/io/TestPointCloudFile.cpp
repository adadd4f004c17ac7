#include <QtTest>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/io/PointCloudFile.h"

using namespace pvgrid;
using pvgrid::test::errorOf;

namespace {

Cloud makeCloud(bool intensity) {
  Cloud cloud;
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3f p(0.1f * i, -0.03f * i, 1.0f + 0.001f * i * i);
    cloud.add(p, Eigen::Vector3f::Zero(), BeamKind::Hit, 0.5f * i, intensity);
  }
  // A no-return beam is not a point: it is not written.
  cloud.add(Eigen::Vector3f(30, 0, 0), Eigen::Vector3f::Zero(), BeamKind::NoReturn, 0.0f,
            intensity);
  return cloud;
}

void compareHits(const Cloud& read, const Cloud& written, bool intensity) {
  QCOMPARE(read.size(), written.hitCount());
  QCOMPARE(read.hitCount(), read.size());
  for (std::size_t i = 0; i < read.size(); ++i)
    QCOMPARE(read.points[i], written.points[i]);
  if (intensity) {
    QCOMPARE(read.intensities.size(), read.size());
    QCOMPARE(read.intensities[7], 3.5f);
  } else {
    QVERIFY(read.intensities.empty());
  }
}

}  // namespace

class TestPointCloudFile : public QObject {
  Q_OBJECT
 private slots:
  void roundTripsExactly_data() {
    QTest::addColumn<QString>("extension");
    QTest::addColumn<bool>("intensity");
    for (const char* ext : {"pcd", "ply", "xyz", "csv", "txt"}) {
      QTest::newRow((std::string(ext) + " xyz").c_str()) << QString(ext) << false;
      QTest::newRow((std::string(ext) + " xyzi").c_str()) << QString(ext) << true;
    }
  }
  void roundTripsExactly() {
    QFETCH(QString, extension);
    QFETCH(bool, intensity);
    const std::string path =
        test::temporaryDirectory("cloud-roundtrip-" + extension.toStdString()) + "/cloud." +
        extension.toStdString();
    const Cloud written = makeCloud(intensity);
    writePointCloud(path, written);
    compareHits(readPointCloud(path), written, intensity);
  }
  void originIsGivenToEveryBeam() {
    const std::string path = test::temporaryDirectory("cloud-origin") + "/c.xyz";
    test::writeText(path, "1 2 3\n4 5 6\n");
    const Cloud cloud = readPointCloud(path, Eigen::Vector3f(0, 0, 1.5f));
    QCOMPARE(cloud.origins[1], Eigen::Vector3f(0, 0, 1.5f));
  }
  void textWithHeaderCommasAndExtraColumns() {
    const std::string dir = test::temporaryDirectory("cloud-text");
    test::writeText(dir + "/a.csv",
                    "X,Y,Z,red,green,blue,intensity\n1,2,3,255,0,0,0.5\n4,5,6,0,0,0,1.5\n");
    const Cloud a = readPointCloud(dir + "/a.csv");
    QCOMPARE(a.size(), std::size_t(2));
    QCOMPARE(a.points[1], Eigen::Vector3f(4, 5, 6));
    QCOMPARE(a.intensities[1], 1.5f);
    test::writeText(dir + "/b.txt", "# comment\n1\t2 3 9 9 9\n4 5 6 9 9 9\n");
    const Cloud b = readPointCloud(dir + "/b.txt");
    QCOMPARE(b.size(), std::size_t(2));
    QVERIFY(b.intensities.empty());  // six columns without names: extra columns ignored
    test::writeText(dir + "/c.xyz", "1 2 3 7\n4 5 6 8\n");
    QCOMPARE(readPointCloud(dir + "/c.xyz").intensities[1], 8.0f);  // four columns: x y z i
  }
  void inconsistentColumnsAreAnError() {
    const std::string path = test::temporaryDirectory("cloud-columns") + "/c.xyz";
    test::writeText(path, "1 2 3\n4 5 6\n7 8\n");
    const std::string message = errorOf([&] { readPointCloud(path); });
    QVERIFY2(message.find("c.xyz:3: expected 3 fields") != std::string::npos, message.c_str());
  }
  void coordinatesBeyondFloatRangeAreAnError() {
    // Points are stored as floats: 1e39 would become inf and be written out as such.
    const std::string dir = test::temporaryDirectory("cloud-float-range");
    test::writeText(dir + "/c.xyz", "1 2 3\n4 1e39 6\n");
    const std::string message = errorOf([&] { readPointCloud(dir + "/c.xyz"); });
    QVERIFY2(message.find("c.xyz:2:3: expected a number within float range (+-3.4e38) for y, "
                          "found '1e39'") != std::string::npos,
             message.c_str());
    test::writeText(dir + "/d.xyz", "1 2 3\n4 3e38 -3e38\n");  // within range: read
    QCOMPARE(readPointCloud(dir + "/d.xyz").size(), std::size_t(2));
  }
  void unknownExtensionIsAnError() {
    QVERIFY_EXCEPTION_THROWN(readPointCloud("/tmp/cloud.las"), ParseError);
    QVERIFY_EXCEPTION_THROWN(writePointCloud("/tmp/cloud.las", makeCloud(false)), InvalidArgument);
  }
};

PVGRID_IO_SUITE(TestPointCloudFile);
#include "TestPointCloudFile.moc"
