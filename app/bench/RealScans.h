#pragma once
/// \file RealScans.h
/// Loads the 3DTK nodding-laser scans of ../shared/realdata into map-frame clouds for the map
/// benchmark (a small self-contained reader; pvgrid::readThreeDtkScan is the product's reader).

#include <string>
#include <vector>

#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::bench {

/// One scan in the map frame: beams with the scanner position as every beam's origin.
struct RealScan {
  /// Beams in the map frame (Hit and NoReturn).
  Cloud cloud;
  /// Scanner position in the map frame.
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
};

/// Reads scanNNN.3d and scanNNN.pose for NNN = 0 .. count-1 from `folder`: cm -> m,
/// (x, y, z)_3dtk -> (z, -x, y), points nearer than 15 cm dropped, r > 3270 cm as NoReturn.
std::vector<RealScan> loadRealScans(const std::string& folder, int count);

}  // namespace pvgrid::bench
