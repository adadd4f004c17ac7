#include "pvgrid/io/ThreeDtk.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include "TextLines.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"

namespace pvgrid {
namespace {

namespace fs = std::filesystem;
using io::TextField;
using io::TextLines;

/// 3DTK's no-return value is 3276.7 cm; anything beyond this is treated as one.
constexpr double kNoReturnThresholdCm = 3270.0;

/// M: 3DTK axes (x sideways, y up, z forward; left-handed) -> pvgrid axes (x forward, y left,
/// z up): (x, y, z)_pvgrid = (z, -x, y)_3dtk. det(M) = -1: it flips the handedness.
Eigen::Matrix3d axisMatrix() {
  Eigen::Matrix3d m;
  m << 0, 0, 1,  //
      -1, 0, 0,  //
      0, 1, 0;
  return m;
}

/// A 3DTK pose (rotation in 3DTK axes, translation in cm) in pvgrid's frame: R' = M R M^T,
/// t' = M t / 100.
Pose poseFromThreeDtk(const Eigen::Matrix3d& r, const Eigen::Vector3d& t_cm) {
  const Eigen::Matrix3d m = axisMatrix();
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = m * r * m.transpose();
  transform.translation() = m * t_cm / 100.0;
  return Pose::fromIsometry(transform);
}

/// 3DTK's Euler angles (degrees): R = Rx(theta_x) Ry(theta_y) Rz(theta_z), standard right-hand
/// rotation matrices applied to the 3DTK coordinates (checked against the .frames matrices).
Eigen::Matrix3d threeDtkRotation(const Eigen::Vector3d& theta_deg) {
  return (Eigen::AngleAxisd(degToRad(theta_deg.x()), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(degToRad(theta_deg.y()), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(degToRad(theta_deg.z()), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

/// Reads the next non-blank line as exactly `count` finite numbers.
Eigen::VectorXd numberLine(TextLines& lines, int count, const std::string& what) {
  while (lines.next()) {
    if (io::trimBlanks(lines.line()).empty())
      continue;
    const std::vector<TextField> fields = io::splitWhitespace(lines.line());
    if (fields.size() != static_cast<std::size_t>(count)) {
      lines.failFieldCount(count, fields.size(), what);
    }
    Eigen::VectorXd v(count);
    for (int i = 0; i < count; ++i)
      v[i] = lines.finiteNumber(fields[i], what);
    return v;
  }
  throw ParseError(lines.path(), lines.lineNumber() + 1, 0, what, "the end of the file");
}

/// True for a `360 x 225`-style first line of older 3DTK files.
bool isSizeHeader(const std::vector<TextField>& fields) {
  return fields.size() == 3 && (fields[1].text == "x" || fields[1].text == "X") &&
         io::parseNumber(fields[0].text) && io::parseNumber(fields[2].text);
}

int scanNumber(const fs::path& file) {
  static const std::regex pattern(R"(scan(\d+)\.3d)");
  std::smatch match;
  const std::string name = file.filename().string();
  if (!std::regex_match(name, match, pattern))
    return -1;
  return std::stoi(match[1].str());
}

}  // namespace

Eigen::Vector3d fromThreeDtk(const Eigen::Vector3d& p_cm) {
  return Eigen::Vector3d(p_cm.z(), -p_cm.x(), p_cm.y()) / 100.0;
}

SensorModel threeDtkSensor() {
  SensorModel sensor;
  sensor.name = "3DTK nodding 2D laser (180 deg, 0.5 deg)";
  sensor.beams = 361;
  sensor.angle_min = degToRad(-90.0);
  sensor.angle_increment = degToRad(0.5);
  // The near readings of these scans cluster between 9.4 and 17.x cm (the README's "about 10 cm"
  // plus the scanner's own housing at the ends of each line); 18 cm is the first gap in the data.
  sensor.range_min = 0.18;
  sensor.range_max = 32.0;
  return sensor;
}

Cloud readThreeDtkScan(const std::string& path, const SensorModel& sensor) {
  TextLines lines(path);
  if (lines.blank())
    lines.failEmpty("3DTK points 'x y z' (cm)");
  Cloud cloud;
  cloud.reserve(81360);
  bool first = true;
  std::size_t columns = 0;
  const Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  while (lines.next()) {
    const std::vector<TextField> fields = io::splitWhitespace(lines.line());
    if (fields.empty())
      continue;
    if (first && isSizeHeader(fields)) {
      first = false;
      continue;
    }
    first = false;
    if (columns == 0)
      columns = fields.size() == 4 ? 4 : 3;
    if (fields.size() != columns)
      lines.failFieldCount(columns, fields.size(), "x y z in cm");
    const Eigen::Vector3d p_cm(lines.finiteNumber(fields[0], "x (cm)"),
                               lines.finiteNumber(fields[1], "y (cm)"),
                               lines.finiteNumber(fields[2], "z (cm)"));
    const double r_cm = p_cm.norm();
    const Eigen::Vector3d p = fromThreeDtk(p_cm);
    const double r = r_cm / 100.0;
    const BeamKind kind = r_cm > kNoReturnThresholdCm ? BeamKind::NoReturn : sensor.classify(r);
    if (kind == BeamKind::Invalid)
      continue;
    if (kind == BeamKind::NoReturn) {
      // Free space only: the end point lies at range_max along the beam (as for sweeps).
      const double reach = std::min(r, sensor.range_max);
      cloud.add((p * (reach / r)).cast<float>(), origin, kind);
    } else {
      cloud.add(p.cast<float>(), origin, kind);
    }
  }
  if (cloud.empty()) {
    throw ParseError(path, lines.lineNumber(), 0, "at least one point farther than range_min",
                     "none");
  }
  return cloud;
}

Pose readThreeDtkPose(const std::string& path) {
  TextLines lines(path);
  if (lines.blank())
    lines.failEmpty("a 3DTK pose: 'x y z' (cm), then 'theta_x theta_y theta_z' (deg)");
  const Eigen::Vector3d t_cm = numberLine(lines, 3, "the position 'x y z' in cm");
  const Eigen::Vector3d theta =
      numberLine(lines, 3, "the angles 'theta_x theta_y theta_z' in degrees");
  return poseFromThreeDtk(threeDtkRotation(theta), t_cm);
}

Pose readThreeDtkFrames(const std::string& path) {
  TextLines lines(path);
  if (lines.blank())
    lines.failEmpty("3DTK frames: 16 matrix numbers and a type code per line");
  Eigen::Matrix4d last;
  std::size_t last_line = 0;
  while (lines.next()) {
    const std::vector<TextField> fields = io::splitWhitespace(lines.line());
    if (fields.empty())
      continue;
    if (fields.size() != 17 && fields.size() != 16) {
      lines.failFieldCount(17, fields.size(), "a column-major 4x4 matrix and a type code");
    }
    for (int i = 0; i < 16; ++i) {
      last(i % 4, i / 4) = lines.finiteNumber(fields[i], "matrix element " + std::to_string(i + 1));
    }
    last_line = lines.lineNumber();
  }
  if (last_line == 0)
    lines.failEmpty("3DTK frames");
  const Eigen::Matrix3d r = last.topLeftCorner<3, 3>();
  if (!(r * r.transpose()).isIdentity(1e-3) || r.determinant() < 0.0) {
    throw ParseError(path, last_line, 0, "a rotation matrix in the first 3 columns",
                     "a matrix that is not orthonormal");
  }
  return poseFromThreeDtk(r, last.topRightCorner<3, 1>());
}

Dataset readThreeDtkFolder(const std::string& folder, Progress& progress) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw FileError(folder, "open", "not a folder");
  std::vector<std::pair<int, fs::path>> scans;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const int n = scanNumber(entry.path());
    if (n < 0)
      continue;
    if (!entry.is_regular_file()) {
      // A folder (or other non-file) named like a scan would silently drop a stop.
      throw FileError(entry.path().string(), "read", "it is named like a scan but is not a file");
    }
    scans.emplace_back(n, entry.path());
  }
  if (scans.empty())
    throw FileError(folder, "read", "no scanNNN.3d files in the folder");
  std::sort(scans.begin(), scans.end());

  Dataset dataset;
  dataset.kind = DatasetKind::ThreeDtk;
  dataset.source = folder;
  dataset.name = fs::absolute(folder).lexically_normal().filename().string();
  if (dataset.name.empty())
    dataset.name = fs::absolute(folder).parent_path().filename().string();
  dataset.sensor = threeDtkSensor();
  Pose previous;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    throwIfCancelled(progress);
    progress.update(static_cast<double>(k) / scans.size(),
                    "reading " + scans[k].second.filename().string());
    fs::path base = scans[k].second;
    base.replace_extension();
    const fs::path pose_file = fs::path(base) += ".pose";
    const fs::path frames_file = fs::path(base) += ".frames";
    if (!fs::is_regular_file(pose_file, ec)) {
      throw FileError(pose_file.string(), "open",
                      fs::exists(pose_file, ec)
                          ? "it is not a file (every scanNNN.3d needs its scanNNN.pose file)"
                          : "every scanNNN.3d needs its scanNNN.pose (the odometry)");
    }
    Stop stop;
    stop.name = base.filename().string();
    stop.source = scans[k].second.string();
    stop.data = readThreeDtkScan(stop.source, dataset.sensor);
    const Pose pose = readThreeDtkPose(pose_file.string());
    stop.odometry = k == 0 ? pose : Pose::between(previous, pose);
    previous = pose;
    if (fs::is_regular_file(frames_file, ec))
      stop.reference = readThreeDtkFrames(frames_file.string());
    dataset.stops.push_back(std::move(stop));
  }
  progress.update(1.0, "scans read");
  return dataset;
}

}  // namespace pvgrid
