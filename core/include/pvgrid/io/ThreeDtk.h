#pragma once
/// \file ThreeDtk.h
/// 3DTK "uos" scan folders: scanNNN.3d (points, cm, left-handed: x sideways, y up, z forward),
/// scanNNN.pose (x y z in cm, Euler angles in degrees), optional scanNNN.frames (slam6D's ICP).
/// Everything is converted into pvgrid's right-handed metre frame (x forward, y left, z up):
/// (x, y, z)_pvgrid = (z, -x, y)_3dtk / 100.

#include <string>

#include <Eigen/Core>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"

namespace pvgrid {

/// The value 3DTK scanners write for "no return": 3276.7 cm.
inline constexpr double kThreeDtkNoReturnCm = 3276.7;

/// Maps a 3DTK point or vector (cm, left-handed) to pvgrid's frame (m, right-handed).
Eigen::Vector3d fromThreeDtk(const Eigen::Vector3d& p_cm);

/// Reads one scanNNN.3d into a cloud in the scanner frame (origin 0). Points at the no-return
/// range become NoReturn beams; points nearer than `sensor.range_min` are dropped.
Cloud readThreeDtkScan(const std::string& path, const SensorModel& sensor);

/// Reads a scanNNN.pose into a pose in pvgrid's frame.
Pose readThreeDtkPose(const std::string& path);

/// Reads the final (last-line) pose of a scanNNN.frames file into pvgrid's frame.
Pose readThreeDtkFrames(const std::string& path);

/// Reads a folder of scanNNN.3d (+ .pose, optional .frames) as a dataset: stops in scan order,
/// U_k from consecutive .pose files, .frames as reference poses. Reports progress per scan.
Dataset readThreeDtkFolder(const std::string& folder, Progress& progress = nullProgress());

/// The sensor model used for 3DTK scans (180 degrees, 0.5 degree steps, range 0.18-32 m; 0.18 m
/// found from the data, see docs/formats.md).
SensorModel threeDtkSensor();

}  // namespace pvgrid
