#include "RealScans.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "pvgrid/Error.h"
#include "pvgrid/Units.h"

namespace pvgrid::bench {
namespace {

constexpr double kNearLimitCm = 15.0;
constexpr double kNoReturnCm = 3270.0;

/// (x, y, z)_3dtk in cm -> pvgrid metres.
Eigen::Vector3d toPvgrid(const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.z(), -p.x(), p.y()) / 100.0;
}

std::string scanName(const std::string& folder, int index, const char* extension) {
  char name[32];
  std::snprintf(name, sizeof(name), "/scan%03d.%s", index, extension);
  return folder + name;
}

}  // namespace

std::vector<RealScan> loadRealScans(const std::string& folder, int count) {
  std::vector<RealScan> scans;
  for (int s = 0; s < count; ++s) {
    const std::string pose_path = scanName(folder, s, "pose");
    std::ifstream pose_file(pose_path);
    if (!pose_file)
      throw FileError(pose_path, "open");
    Eigen::Vector3d t_cm;
    Eigen::Vector3d angles_deg;
    pose_file >> t_cm.x() >> t_cm.y() >> t_cm.z() >> angles_deg.x() >> angles_deg.y() >>
        angles_deg.z();
    if (!pose_file)
      throw ParseError(pose_path, 1, 0, "six numbers");
    const Eigen::Matrix3d r =
        (Eigen::AngleAxisd(degToRad(angles_deg.x()), Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(degToRad(angles_deg.y()), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(degToRad(angles_deg.z()), Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();

    const std::string path = scanName(folder, s, "3d");
    std::ifstream file(path);
    if (!file)
      throw FileError(path, "open");
    RealScan scan;
    scan.origin = toPvgrid(t_cm).cast<float>();
    std::string line;
    std::size_t line_number = 0;
    while (std::getline(file, line)) {
      ++line_number;
      std::istringstream fields(line);
      Eigen::Vector3d q;
      if (!(fields >> q.x() >> q.y() >> q.z())) {
        if (line_number == 1)
          continue;  // an optional "360 x 225" header
        throw ParseError(path, line_number, 0, "x y z", line);
      }
      const double range = q.norm();
      if (range < kNearLimitCm)
        continue;
      const BeamKind kind = range > kNoReturnCm ? BeamKind::NoReturn : BeamKind::Hit;
      const Eigen::Vector3f p = toPvgrid(r * q + t_cm).cast<float>();
      scan.cloud.add(p, scan.origin, kind);
    }
    scans.push_back(std::move(scan));
  }
  return scans;
}

}  // namespace pvgrid::bench
