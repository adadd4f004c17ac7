#include <cmath>
#include <optional>
#include <string>

#include "TextFormat.h"
#include "TextLines.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/SweepCsv.h"

namespace pvgrid {
namespace {

using io::TextField;
using io::TextLines;

constexpr const char* kMagic = "# pvgrid-sweep 1";

/// The `# key=value` values found in the comments.
struct SweepKeys {
  std::optional<int> beams;
  std::optional<double> angle_min, angle_increment, range_min, range_max;
  std::optional<double> t_initial, t_final, tilt_start, tilt_end;
  std::size_t beams_line = 0;
};

/// The column layout given by the header row.
struct SweepHeader {
  int beams = 0;
  bool intensities = false;
  std::size_t fieldCount() const {
    return 2 + static_cast<std::size_t>(beams) * (intensities ? 2 : 1);
  }
};

void checkMagic(TextLines& lines) {
  if (lines.blank())
    lines.failEmpty(std::string("'") + kMagic + "' as the first line");
  lines.next();
  const std::string_view first = io::trimBlanks(lines.line());
  if (first == kMagic)
    return;
  if (first.rfind("# pvgrid-sweep", 0) == 0) {
    lines.fail(1, "version 1 ('" + std::string(kMagic) + "')", io::describeText(first));
  }
  lines.fail(1, std::string("'") + kMagic + "' as the first line", io::describeText(first));
}

/// Reads one `# key=value` comment; other comments are ignored.
void readKeyComment(const TextLines& lines, SweepKeys& keys) {
  std::string_view body = lines.line();
  const std::size_t hash = body.find('#');
  body = body.substr(hash + 1);
  const std::size_t eq = body.find('=');
  if (eq == std::string_view::npos)
    return;
  const std::string key(io::trimBlanks(body.substr(0, eq)));
  const std::string_view raw_value = body.substr(eq + 1);
  std::size_t lead = 0;
  while (lead < raw_value.size() && (raw_value[lead] == ' ' || raw_value[lead] == '\t'))
    ++lead;
  const TextField field{io::trimBlanks(raw_value), hash + 1 + eq + 1 + lead + 1};
  auto number = [&]() { return lines.finiteNumber(field, "'" + key + "'"); };
  if (key == "beams") {
    const double v = number();
    if (v < 1 || v != std::floor(v) || v > 1e7) {
      lines.fail(field.column, "a positive whole number for 'beams'", io::describeText(field.text));
    }
    keys.beams = static_cast<int>(v);
    keys.beams_line = lines.lineNumber();
  } else if (key == "angle_min") {
    keys.angle_min = number();
  } else if (key == "angle_increment") {
    keys.angle_increment = number();
    if (*keys.angle_increment <= 0.0) {
      lines.fail(field.column, "a positive 'angle_increment'", io::describeText(field.text));
    }
  } else if (key == "range_min") {
    keys.range_min = number();
    if (*keys.range_min < 0.0)
      lines.fail(field.column, "'range_min' >= 0", io::describeText(field.text));
  } else if (key == "range_max") {
    keys.range_max = number();
    if (*keys.range_max <= 0.0)
      lines.fail(field.column, "'range_max' > 0", io::describeText(field.text));
  } else if (key == "t_initial") {
    keys.t_initial = number();
  } else if (key == "t_final") {
    keys.t_final = number();
  } else if (key == "tilt_start") {
    keys.tilt_start = number();
  } else if (key == "tilt_end") {
    keys.tilt_end = number();
  }
}

SweepHeader readHeader(const TextLines& lines, const SweepKeys& keys) {
  const std::vector<TextField> fields = io::splitFields(lines.line(), ',');
  auto expect = [&](std::size_t i, const std::string& name) {
    if (i >= fields.size()) {
      lines.fail(0, "header column '" + name + "'", "the end of the header row");
    }
    if (fields[i].text != name) {
      lines.fail(fields[i].column, "header column '" + name + "'",
                 io::describeText(fields[i].text));
    }
  };
  expect(0, "time");
  expect(1, "tilt");
  SweepHeader header;
  std::size_t i = 2;
  while (i < fields.size() && fields[i].text == "r" + std::to_string(i - 2))
    ++i;
  header.beams = static_cast<int>(i - 2);
  if (header.beams == 0)
    expect(2, "r0");
  if (keys.beams && *keys.beams != header.beams) {
    const std::size_t column = i < fields.size() ? fields[i].column : 0;
    lines.fail(column,
               "r0..r" + std::to_string(*keys.beams - 1) + " (" + std::to_string(*keys.beams) +
                   " range columns, as '# beams=' on line " + std::to_string(keys.beams_line) +
                   " says)",
               std::to_string(header.beams) + " range columns");
  }
  if (i < fields.size()) {
    if (fields[i].text != "i0") {
      lines.fail(
          fields[i].column,
          "header column 'r" + std::to_string(header.beams) + "', 'i0' or the end of the row",
          io::describeText(fields[i].text));
    }
    header.intensities = true;
    for (int j = 0; j < header.beams; ++j)
      expect(i + j, "i" + std::to_string(j));
    if (fields.size() > header.fieldCount()) {
      lines.fail(fields[header.fieldCount()].column,
                 "the end of the header row after 'i" + std::to_string(header.beams - 1) + "'",
                 io::describeText(fields[header.fieldCount()].text));
    }
  }
  return header;
}

/// A range field: empty, 0, NaN, +inf or above range_max are no-return readings (kept as given).
float readRange(const TextLines& lines, const TextField& field, int step) {
  if (field.text.empty())
    return std::nanf("");
  const double value = lines.anyNumber(field, "range r" + std::to_string(step));
  if (value < 0.0) {
    lines.fail(field.column, "a range >= 0 for r" + std::to_string(step) + " (metres)",
               io::describeText(field.text));
  }
  return static_cast<float>(value);
}

SweepLine readLine(const TextLines& lines, const SweepHeader& header, double previous_time) {
  const std::vector<TextField> fields = io::splitFields(lines.line(), ',');
  if (fields.size() != header.fieldCount()) {
    lines.failFieldCount(header.fieldCount(), fields.size(),
                         header.intensities
                             ? "time, tilt, ranges and intensities"
                             : "time, tilt and " + std::to_string(header.beams) + " ranges");
  }
  SweepLine line;
  line.time = lines.finiteNumber(fields[0], "time (seconds)");
  if (line.time < previous_time) {
    lines.fail(fields[0].column, "a time >= the previous line's (lines in time order)",
               io::describeText(fields[0].text));
  }
  if (!fields[1].text.empty()) {
    line.tilt = lines.anyNumber(fields[1], "tilt (radians)");
    if (!std::isfinite(line.tilt)) {
      lines.fail(fields[1].column, "a finite tilt in radians, or an empty field to interpolate",
                 io::describeText(fields[1].text));
    }
  }
  line.ranges.resize(static_cast<std::size_t>(header.beams));
  for (int j = 0; j < header.beams; ++j)
    line.ranges[j] = readRange(lines, fields[2 + j], j);
  if (header.intensities) {
    line.intensities.resize(static_cast<std::size_t>(header.beams));
    for (int j = 0; j < header.beams; ++j) {
      line.intensities[j] = static_cast<float>(
          lines.finiteNumber(fields[2 + header.beams + j], "intensity i" + std::to_string(j)));
    }
  }
  return line;
}

void applySensorKeys(const TextLines& lines, const SweepKeys& keys, SensorModel& sensor) {
  if (keys.angle_min)
    sensor.angle_min = *keys.angle_min;
  if (keys.angle_increment)
    sensor.angle_increment = *keys.angle_increment;
  if (keys.range_min)
    sensor.range_min = *keys.range_min;
  if (keys.range_max)
    sensor.range_max = *keys.range_max;
  if (sensor.range_max <= sensor.range_min) {
    throw ParseError(lines.path(), 0, 0, "range_max > range_min",
                     "range_min=" + std::to_string(sensor.range_min) +
                         ", range_max=" + std::to_string(sensor.range_max));
  }
}

void fillTiming(const TextLines& lines, const SweepKeys& keys, Sweep& sweep,
                std::size_t first_untilted_line) {
  sweep.t_initial = keys.t_initial.value_or(sweep.lines.front().time);
  sweep.t_final = keys.t_final.value_or(sweep.lines.back().time);
  // The tilt of each beam is interpolated over [t_initial, t_final]: an empty or reversed
  // interval given in the comments is an error, not another map.
  if ((keys.t_initial || keys.t_final) && !(sweep.t_final > sweep.t_initial)) {
    throw ParseError(
        lines.path(), 0, 0, "'# t_final=' after '# t_initial=' (the sweep's timing)",
        "t_initial=" + io::shortest(sweep.t_initial) + ", t_final=" + io::shortest(sweep.t_final));
  }
  if (keys.tilt_start && keys.tilt_end) {
    sweep.phi_start = *keys.tilt_start;
    sweep.phi_end = *keys.tilt_end;
    return;
  }
  if (first_untilted_line != 0) {
    throw ParseError(lines.path(), first_untilted_line, 0,
                     "'# tilt_start=' and '# tilt_end=' comments (line " +
                         std::to_string(first_untilted_line) +
                         " has an empty tilt, to be interpolated from them)",
                     "no such comments");
  }
  sweep.phi_start = keys.tilt_start.value_or(sweep.lines.front().tilt);
  sweep.phi_end = keys.tilt_end.value_or(sweep.lines.back().tilt);
}

}  // namespace

Sweep readSweepCsv(const std::string& path, SensorModel& sensor) {
  TextLines lines(path);
  checkMagic(lines);
  SweepKeys keys;
  std::optional<SweepHeader> header;
  Sweep sweep;
  std::size_t first_untilted_line = 0;
  while (lines.next()) {
    const std::string_view text = io::trimBlanks(lines.line());
    if (text.empty())
      continue;
    if (text.front() == '#') {
      readKeyComment(lines, keys);
      continue;
    }
    if (!header) {
      header = readHeader(lines, keys);
      continue;
    }
    const double previous = sweep.lines.empty() ? -INFINITY : sweep.lines.back().time;
    sweep.lines.push_back(readLine(lines, *header, previous));
    if (!sweep.lines.back().hasTilt() && first_untilted_line == 0) {
      first_untilted_line = lines.lineNumber();
    }
  }
  if (!header) {
    throw ParseError(path, lines.lineNumber() + 1, 0, "the header row 'time,tilt,r0,...'",
                     "the end of the file");
  }
  if (sweep.lines.empty()) {
    throw ParseError(path, lines.lineNumber() + 1, 0, "at least one scan line after the header",
                     "the end of the file");
  }
  applySensorKeys(lines, keys, sensor);
  sensor.beams = header->beams;
  fillTiming(lines, keys, sweep, first_untilted_line);
  return sweep;
}

}  // namespace pvgrid
