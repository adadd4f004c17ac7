#pragma once
/// \file SweepCsv.h
/// The native sweep CSV format (docs/formats.md): `# pvgrid-sweep 1`, `# key=value` comments,
/// a header row `time,tilt,r0,...,r{N-1}[,i0,...,i{N-1}]`, one row per scan line.

#include <string>

#include "pvgrid/sweep/SensorModel.h"
#include "pvgrid/sweep/Sweep.h"

namespace pvgrid {

/// Reads a sweep CSV. Keys found in the file's comments override the fields of `sensor`
/// (angle_min, angle_increment, range_min, range_max); the sweep's timing keys fill the Sweep.
/// Throws ParseError naming file, line and column on any malformed content.
Sweep readSweepCsv(const std::string& path, SensorModel& sensor);

/// Writes a sweep CSV (ranges in metres with millimetre resolution, no-return as 0), atomically.
void writeSweepCsv(const std::string& path, const Sweep& sweep, const SensorModel& sensor);

/// The text writeSweepCsv writes; throws InvalidArgument naming `path` for a sweep that does not
/// fit the sensor (line widths, negative ranges).
std::string sweepCsvText(const Sweep& sweep, const SensorModel& sensor, const std::string& path);

}  // namespace pvgrid
