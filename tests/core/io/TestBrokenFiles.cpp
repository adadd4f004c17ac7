#include <QtTest>

#include <fstream>
#include <sstream>

#include "IoTestMain.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/io/SceneJson.h"
#include "pvgrid/io/ThreeDtk.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/OctomapFile.h"

using namespace pvgrid;

namespace {

std::string corpus(const std::string& file) {
  return test::sourcePath("tests/data/broken/" + file);
}

/// Runs the reader named in EXPECTED.txt on `path`.
void runReader(const std::string& reader, const std::string& path) {
  if (reader == "load") {
    loadDataset(path);
  } else if (reader == "scene") {
    readSceneJson(path);
  } else if (reader == "scan") {
    readThreeDtkScan(path, threeDtkSensor());
  } else if (reader == "pose") {
    readThreeDtkPose(path);
  } else if (reader == "frames") {
    readThreeDtkFrames(path);
  } else if (reader == "map") {
    readMapFile(path);
  } else {
    QFAIL(("unknown reader in EXPECTED.txt: " + reader).c_str());
  }
}

}  // namespace

class TestBrokenFiles : public QObject {
  Q_OBJECT
 private slots:
  void everyBrokenFileGivesAPreciseError_data() {
    QTest::addColumn<QString>("reader");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");
    std::ifstream table(corpus("EXPECTED.txt"));
    QVERIFY2(table, "tests/data/broken/EXPECTED.txt is missing");
    std::string line;
    int row = 0;
    while (std::getline(table, line)) {
      if (line.empty() || line[0] == '#')
        continue;
      std::istringstream fields(line);
      std::string reader, file, expected;
      std::getline(fields, reader, '\t');
      std::getline(fields, file, '\t');
      std::getline(fields, expected);
      QTest::newRow((std::to_string(++row) + " " + file).c_str())
          << QString::fromStdString(reader) << QString::fromStdString(file)
          << QString::fromStdString(expected);
    }
    QVERIFY(row >= 25);
  }
  void everyBrokenFileGivesAPreciseError() {
    QFETCH(QString, reader);
    QFETCH(QString, file);
    QFETCH(QString, expected);
    if (reader == "map" && (file.endsWith(".bt") || file.endsWith(".ot")) && !octomapSupported())
      QSKIP("pvgrid is built without OctoMap");
    std::string message;
    try {
      runReader(reader.toStdString(), corpus(file.toStdString()));
    } catch (const Error& e) {
      message = e.what();
    }
    QVERIFY2(!message.empty(), "no pvgrid::Error thrown");
    const std::string name = file.toStdString();
    QVERIFY2(message.find(name.substr(name.find_last_of('/') + 1)) != std::string::npos,
             message.c_str());
    QVERIFY2(message.find(expected.toStdString()) != std::string::npos, message.c_str());
  }
};

PVGRID_IO_SUITE(TestBrokenFiles);
#include "TestBrokenFiles.moc"
