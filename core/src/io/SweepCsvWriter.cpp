#include <cmath>
#include <string>

#include "TextFormat.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/io/SweepCsv.h"

namespace pvgrid {
namespace {

void appendKey(std::string& out, const char* key, double value) {
  out += "# ";
  out += key;
  out += '=';
  io::appendShortest(out, value);
  out += '\n';
}

/// Checks that every line has one range per beam, and intensities on all lines or none.
bool checkShape(const Sweep& sweep, const SensorModel& sensor, const std::string& path) {
  if (sweep.lines.empty())
    throw InvalidArgument("cannot write '" + path + "': the sweep has no lines");
  const bool intensities = !sweep.lines.front().intensities.empty();
  for (std::size_t i = 0; i < sweep.lines.size(); ++i) {
    const SweepLine& line = sweep.lines[i];
    if (line.ranges.size() != static_cast<std::size_t>(sensor.beams)) {
      throw InvalidArgument("cannot write '" + path + "': line " + std::to_string(i) + " has " +
                            std::to_string(line.ranges.size()) + " ranges, the sensor " +
                            std::to_string(sensor.beams) + " beams");
    }
    if (line.intensities.size() != (intensities ? line.ranges.size() : 0)) {
      throw InvalidArgument("cannot write '" + path + "': line " + std::to_string(i) +
                            " has intensities unlike line 0 (all lines or none)");
    }
    if (!std::isfinite(line.time)) {
      throw InvalidArgument("cannot write '" + path + "': line " + std::to_string(i) +
                            " has a non-finite time");
    }
  }
  return intensities;
}

void appendRange(std::string& out, float range, const SensorModel& sensor, const std::string& path,
                 std::size_t line, std::size_t step) {
  if (sensor.classify(range) == BeamKind::NoReturn) {
    out += '0';
  } else if (range < 0.0f) {
    throw InvalidArgument("cannot write '" + path + "': negative range at line " +
                          std::to_string(line) + ", step " + std::to_string(step));
  } else {
    io::appendFixed(out, range, 3);
  }
}

}  // namespace

std::string sweepCsvText(const Sweep& sweep, const SensorModel& sensor, const std::string& path) {
  const bool intensities = checkShape(sweep, sensor, path);
  std::string out = "# pvgrid-sweep 1\n";
  out += "# beams=" + std::to_string(sensor.beams) + "\n";
  appendKey(out, "angle_min", sensor.angle_min);
  appendKey(out, "angle_increment", sensor.angle_increment);
  appendKey(out, "range_min", sensor.range_min);
  appendKey(out, "range_max", sensor.range_max);
  appendKey(out, "t_initial", sweep.t_initial);
  appendKey(out, "t_final", sweep.t_final);
  appendKey(out, "tilt_start", sweep.phi_start);
  appendKey(out, "tilt_end", sweep.phi_end);
  out += "time,tilt";
  for (int j = 0; j < sensor.beams; ++j)
    out += ",r" + std::to_string(j);
  if (intensities) {
    for (int j = 0; j < sensor.beams; ++j)
      out += ",i" + std::to_string(j);
  }
  out += '\n';
  for (std::size_t i = 0; i < sweep.lines.size(); ++i) {
    const SweepLine& line = sweep.lines[i];
    io::appendShortest(out, line.time);
    out += ',';
    if (std::isfinite(line.tilt))
      io::appendShortest(out, line.tilt);  // else: interpolate
    for (std::size_t j = 0; j < line.ranges.size(); ++j) {
      out += ',';
      appendRange(out, line.ranges[j], sensor, path, i, j);
    }
    for (float intensity : line.intensities) {
      out += ',';
      io::appendShortest(out, std::isfinite(intensity) ? intensity : 0.0f);
    }
    out += '\n';
  }
  return out;
}

void writeSweepCsv(const std::string& path, const Sweep& sweep, const SensorModel& sensor) {
  const std::string text = sweepCsvText(sweep, sensor, path);
  writeFileAtomically(
      path, [&](std::ostream& out) { out.write(text.data(), text.size()); }, true);
}

}  // namespace pvgrid
