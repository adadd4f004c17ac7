#pragma once
/// \file MapInput.h
/// What `pvgrid build` and `pvgrid bench` integrate: any input loadDataset reads, each stop's
/// beams placed in the world frame by a pose source (odometry poses for now; the registration
/// session's filters plug in as another PoseSource).

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "CommandLine.h"
#include "pvgrid/dataset/Dataset.h"

namespace pvgrid::cli {

/// The world pose of stop k.
using PoseSource = std::function<Pose(std::size_t k)>;

/// Stop k's pose as the odometry chain U_0 (+) ... (+) U_k (Dataset::odometryPose).
PoseSource odometryPoseSource(const Dataset& dataset);

/// The sensor position a single-cloud input is given with `--origin X,Y,Z`: nullopt when the
/// option is absent; throws InvalidArgument when it is malformed or the input is not a cloud.
std::optional<Eigen::Vector3f> cloudOriginOption(const ParsedArgs& args, const Dataset& dataset);

/// Stop k's beams in the world frame: the robot-frame cloud (with every beam origin moved to
/// `cloud_origin` when given) transformed by poses(k).
Cloud worldCloud(const Dataset& dataset, std::size_t k, const PoseSource& poses,
                 const std::optional<Eigen::Vector3f>& cloud_origin);

/// The map file kind of `path` by its extension ("pvg", "bt", "ot"); throws InvalidArgument
/// naming `option` for any other extension.
std::string requireMapFormat(const std::string& path, const std::string& option);

}  // namespace pvgrid::cli
