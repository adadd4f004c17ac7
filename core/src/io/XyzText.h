#pragma once
/// \file XyzText.h
/// Private helper: point clouds as XYZ/CSV/TXT text (`x y z [intensity]` per line).

#include <string>

#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::io {

/// Reads a text cloud; every point becomes a Hit beam from `origin`.
Cloud readXyzText(const std::string& path, const Eigen::Vector3f& origin);
/// Writes the Hit points as text, comma separated with a header row when `csv`, else spaces.
void writeXyzText(const std::string& path, const Cloud& cloud, bool csv);

}  // namespace pvgrid::io
