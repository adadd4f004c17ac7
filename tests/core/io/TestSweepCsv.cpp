#include <QtTest>

#include <cmath>
#include <filesystem>
#include <limits>

#include "IoTestMain.h"
#include "IoTestSupport.h"
#include "TestData.h"
#include "pvgrid/io/SweepCsv.h"

using namespace pvgrid;
using pvgrid::test::errorOf;

namespace {

/// A sweep with millimetre ranges, a few no-returns, NaN tilts on some lines and intensities.
Sweep makeSweep(const SensorModel& sensor, int lines, bool intensities) {
  Sweep sweep;
  sweep.t_initial = 0.0;
  sweep.t_final = 0.025 * (lines - 1);
  sweep.phi_start = -0.7853981633974483;
  sweep.phi_end = 0.7853981633974483;
  for (int i = 0; i < lines; ++i) {
    SweepLine line;
    line.time = 0.025 * i;
    line.tilt =
        i % 3 == 1 ? std::numeric_limits<double>::quiet_NaN() : sweep.interpolatedTilt(line.time);
    for (int j = 0; j < sensor.beams; ++j) {
      const int mm = 150 + (j * 37 + i * 101) % 29000;
      float range = static_cast<float>(mm / 1000.0);
      if (j % 97 == 3)
        range = 0.0f;
      if (j % 89 == 5)
        range = std::numeric_limits<float>::quiet_NaN();
      if (j % 83 == 7)
        range = 35.0f;  // beyond range_max: no return
      line.ranges.push_back(range);
      if (intensities)
        line.intensities.push_back(static_cast<float>(j % 250) + 0.5f);
    }
    sweep.lines.push_back(line);
  }
  return sweep;
}

}  // namespace

class TestSweepCsv : public QObject {
  Q_OBJECT
 private slots:
  void writtenSweepReadsBackToTheMillimetre() {
    const std::string path = test::temporaryDirectory("sweep-roundtrip") + "/sweep.csv";
    const SensorModel sensor;
    const Sweep written = makeSweep(sensor, 7, false);
    writeSweepCsv(path, written, sensor);
    SensorModel read_sensor = SensorModel::sickLms();  // every key is overridden by the file
    const Sweep read = readSweepCsv(path, read_sensor);
    QCOMPARE(read_sensor.beams, sensor.beams);
    QCOMPARE(read_sensor.angle_min, sensor.angle_min);
    QCOMPARE(read_sensor.angle_increment, sensor.angle_increment);
    QCOMPARE(read_sensor.range_min, sensor.range_min);
    QCOMPARE(read_sensor.range_max, sensor.range_max);
    QCOMPARE(read.t_initial, written.t_initial);
    QCOMPARE(read.t_final, written.t_final);
    QCOMPARE(read.phi_start, written.phi_start);
    QCOMPARE(read.phi_end, written.phi_end);
    QCOMPARE(read.lines.size(), written.lines.size());
    for (std::size_t i = 0; i < read.lines.size(); ++i) {
      const SweepLine& a = written.lines[i];
      const SweepLine& b = read.lines[i];
      QCOMPARE(b.time, a.time);
      QCOMPARE(b.hasTilt(), a.hasTilt());
      if (a.hasTilt())
        QCOMPARE(b.tilt, a.tilt);
      QCOMPARE(b.ranges.size(), a.ranges.size());
      QVERIFY(b.intensities.empty());
      for (std::size_t j = 0; j < a.ranges.size(); ++j) {
        const BeamKind kind = sensor.classify(a.ranges[j]);
        QCOMPARE(sensor.classify(b.ranges[j]), kind);
        if (kind == BeamKind::NoReturn) {
          QCOMPARE(b.ranges[j], 0.0f);  // written as 0
        } else {
          QCOMPARE(b.ranges[j], a.ranges[j]);  // millimetre values survive exactly
        }
      }
    }
  }
  void writingIsBitForBitDeterministic() {
    const std::string dir = test::temporaryDirectory("sweep-deterministic");
    SensorModel sensor = SensorModel::sickLms();
    const Sweep sweep = makeSweep(sensor, 5, true);
    writeSweepCsv(dir + "/a.csv", sweep, sensor);
    writeSweepCsv(dir + "/b.csv", sweep, sensor);
    const std::string a = test::readBytes(dir + "/a.csv");
    QCOMPARE(test::readBytes(dir + "/b.csv"), a);
    // Reading and writing again reproduces the same text.
    SensorModel again;
    writeSweepCsv(dir + "/c.csv", readSweepCsv(dir + "/a.csv", again), again);
    QCOMPARE(test::readBytes(dir + "/c.csv"), a);
    QVERIFY(a.rfind("# pvgrid-sweep 1\n# beams=361\n", 0) == 0);
  }
  void intensitiesAreReadBack() {
    const std::string path = test::temporaryDirectory("sweep-intensity") + "/s.csv";
    SensorModel sensor = SensorModel::sickLms();
    const Sweep sweep = makeSweep(sensor, 3, true);
    writeSweepCsv(path, sweep, sensor);
    const Sweep read = readSweepCsv(path, sensor);
    QCOMPARE(read.lines[2].intensities.size(), std::size_t(361));
    QCOMPARE(read.lines[2].intensities[10], 10.5f);
  }
  void handWrittenSweepWithCommentsEmptyTiltAndNoReturns() {
    const std::string path = test::temporaryDirectory("sweep-hand") + "/hand.csv";
    test::writeText(path,
                    "# pvgrid-sweep 1\r\n"
                    "# recorded by hand\n"
                    "#beams = 4\n"
                    "# angle_min=-0.5\n"
                    "# angle_increment=0.25\n"
                    "# range_max=20\n"
                    "# tilt_start=-0.4\n"
                    "# tilt_end=0.4\n"
                    "\n"
                    "time,tilt,r0,r1,r2,r3\n"
                    "0.0, -0.4, 1.5, 0, , NaN\n"
                    "# a comment between lines\n"
                    "0.5,,2.25,25.0,+3e0,0.05\n");
    SensorModel sensor;
    const Sweep sweep = readSweepCsv(path, sensor);
    QCOMPARE(sensor.beams, 4);
    QCOMPARE(sensor.angle_min, -0.5);
    QCOMPARE(sensor.angle_increment, 0.25);
    QCOMPARE(sensor.range_max, 20.0);
    QCOMPARE(sensor.range_min, 0.1);  // not in the file: unchanged
    QCOMPARE(sweep.lines.size(), std::size_t(2));
    QCOMPARE(sweep.t_initial, 0.0);  // defaults: first and last line time
    QCOMPARE(sweep.t_final, 0.5);
    QCOMPARE(sweep.phi_start, -0.4);
    QCOMPARE(sweep.phi_end, 0.4);
    QCOMPARE(sweep.lines[0].tilt, -0.4);
    QVERIFY(!sweep.lines[1].hasTilt());
    QCOMPARE(sweep.tiltAt(1, 0.5), 0.4);
    const auto& r0 = sweep.lines[0].ranges;
    QCOMPARE(r0[0], 1.5f);
    QCOMPARE(sensor.classify(r0[1]), BeamKind::NoReturn);
    QCOMPARE(sensor.classify(r0[2]), BeamKind::NoReturn);  // empty field
    QCOMPARE(sensor.classify(r0[3]), BeamKind::NoReturn);
    const auto& r1 = sweep.lines[1].ranges;
    QCOMPARE(sensor.classify(r1[1]), BeamKind::NoReturn);  // above range_max
    QCOMPARE(r1[2], 3.0f);
    QCOMPARE(sensor.classify(r1[3]), BeamKind::Invalid);  // below range_min: kept, classified
  }
  void emptyTiltWithoutTimingKeysIsAnError() {
    const std::string path = test::temporaryDirectory("sweep-notiming") + "/s.csv";
    test::writeText(path, "# pvgrid-sweep 1\ntime,tilt,r0\n0,0.1,1\n1,,2\n");
    SensorModel sensor;
    const std::string message = errorOf([&] { readSweepCsv(path, sensor); });
    QVERIFY2(message.find("s.csv:4:") != std::string::npos, message.c_str());
    QVERIFY2(message.find("tilt_start") != std::string::npos, message.c_str());
  }
  void recordedTiltsGiveTheTimingWhenKeysAreMissing() {
    const std::string path = test::temporaryDirectory("sweep-tilts") + "/s.csv";
    test::writeText(path, "# pvgrid-sweep 1\ntime,tilt,r0\n1,0.1,1\n2,0.3,2\n");
    SensorModel sensor;
    const Sweep sweep = readSweepCsv(path, sensor);
    QCOMPARE(sweep.t_initial, 1.0);
    QCOMPARE(sweep.t_final, 2.0);
    QCOMPARE(sweep.phi_start, 0.1);
    QCOMPARE(sweep.phi_end, 0.3);
    QCOMPARE(sensor.beams, 1);
  }
  void errorsNameLineAndColumn() {
    const std::string path = test::temporaryDirectory("sweep-errors") + "/bad.csv";
    test::writeText(path, "# pvgrid-sweep 1\ntime,tilt,r0,r1\n0,0,1.0,2.0\n0.1,0,1.0,abc\n");
    SensorModel sensor;
    try {
      readSweepCsv(path, sensor);
      QFAIL("no error");
    } catch (const ParseError& e) {
      QCOMPARE(e.line(), std::size_t(4));
      QCOMPARE(e.column(), std::size_t(11));
      QVERIFY2(
          std::string(e.what()).find("bad.csv:4:11: expected a number for range r1, found 'abc'") !=
              std::string::npos,
          e.what());
    }
  }
  void timesMustNotGoBackwards() {
    const std::string path = test::temporaryDirectory("sweep-time") + "/t.csv";
    test::writeText(path, "# pvgrid-sweep 1\ntime,tilt,r0\n1,0,1\n0.5,0,1\n");
    SensorModel sensor;
    const std::string message = errorOf([&] { readSweepCsv(path, sensor); });
    QVERIFY2(message.find("t.csv:4:1: expected a time >=") != std::string::npos, message.c_str());
  }
  void timingKeysMustGiveAForwardInterval() {
    // The tilt is interpolated over [t_initial, t_final]: t_final=0 (or below t_initial) would
    // give another map without a word.
    const std::string dir = test::temporaryDirectory("sweep-timing-keys");
    for (const char* keys : {"# t_final=0\n", "# t_initial=2\n# t_final=1\n", "# t_final=-1\n"}) {
      test::writeText(dir + "/k.csv", std::string("# pvgrid-sweep 1\n# tilt_start=-0.5\n") +
                                          "# tilt_end=0.5\n" + keys + "time,tilt,r0\n0,,1\n1,,2\n");
      SensorModel sensor;
      const std::string message = errorOf([&] { readSweepCsv(dir + "/k.csv", sensor); });
      QVERIFY2(
          message.find("k.csv: expected '# t_final=' after '# t_initial='") != std::string::npos,
          message.c_str());
    }
    test::writeText(dir + "/ok.csv",
                    "# pvgrid-sweep 1\n# t_initial=0\n# t_final=1.2\n# tilt_start=-0.5\n"
                    "# tilt_end=0.5\ntime,tilt,r0\n0,,1\n1,,2\n");
    SensorModel sensor;
    QCOMPARE(readSweepCsv(dir + "/ok.csv", sensor).t_final, 1.2);
  }
  void writerRejectsLinesOfTheWrongLength() {
    const std::string path = test::temporaryDirectory("sweep-shape") + "/s.csv";
    const SensorModel sensor;
    Sweep sweep = makeSweep(sensor, 2, false);
    sweep.lines[1].ranges.pop_back();
    QVERIFY_EXCEPTION_THROWN(writeSweepCsv(path, sweep, sensor), InvalidArgument);
    QVERIFY(!std::filesystem::exists(path));
  }
};

PVGRID_IO_SUITE(TestSweepCsv);
#include "TestSweepCsv.moc"
