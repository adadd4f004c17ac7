#pragma once
/// \file PointCloudFile.h
/// Single point clouds: PCD and PLY (through PCL), XYZ/CSV text (`x y z` per line, optional
/// header line, comma or whitespace separated).

#include <string>

#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// Reads a point cloud; every point becomes a Hit beam from `origin`.
Cloud readPointCloud(const std::string& path,
                     const Eigen::Vector3f& origin = Eigen::Vector3f::Zero());

/// Writes the Hit points of a cloud as .pcd, .ply (binary) or .xyz/.csv text, by extension.
void writePointCloud(const std::string& path, const Cloud& cloud);

}  // namespace pvgrid
