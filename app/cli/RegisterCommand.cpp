// pvgrid register SOURCE TARGET [--init T] [--method M] [--max-distance D] [--json]: aligns two
// clouds with the scan matcher and prints the transform (source into target), fitness and
// convergence.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "Commands.h"
#include "MatcherArgs.h"
#include "pvgrid/Error.h"
#include "pvgrid/Units.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/io/ThreeDtk.h"
#include "pvgrid/pose/PoseDegrees.h"
#include "pvgrid/registration/ScanMatcher.h"

namespace pvgrid::cli {
namespace {

/// A cloud to register and the pose its input records for it (odometry; identity if none).
struct Input {
  Cloud cloud;
  Pose pose;
  /// A 3DTK scan without its .pose file: `pose` is the identity, not a recorded pose.
  std::optional<std::string> missing_pose;
};

/// A 3DTK scanNNN.3d file (with its .pose when present), or stop 0 of any other input.
Input loadInput(const std::string& path) {
  Input input;
  if (lowerExtension(path) == ".3d") {
    input.cloud = readThreeDtkScan(path, threeDtkSensor());
    const std::filesystem::path pose = std::filesystem::path(path).replace_extension(".pose");
    std::error_code ec;
    if (std::filesystem::is_regular_file(pose, ec))
      input.pose = readThreeDtkPose(pose.string());
    else
      input.missing_pose = pose.string();
    return input;
  }
  const Dataset dataset = loadDataset(path);
  if (dataset.stops.empty())
    throw InvalidArgument(path + ": the input has no stop");
  input.cloud = dataset.stopCloud(0);
  input.pose = dataset.odometryPose(0);
  return input;
}

/// --init: 16 numbers (row-major 4x4) or 6 (x, y, z metres; roll, pitch, yaw degrees).
Pose parseInit(const std::string& text) {
  const std::size_t count = std::count(text.begin(), text.end(), ',') + 1;
  if (count == 6) {
    const std::vector<double> v = parseNumberList(text, 6, "--init");
    return Pose::fromXyzRpy(v[0], v[1], v[2], degToRad(v[3]), degToRad(v[4]), degToRad(v[5]));
  }
  if (count != 16) {
    throw InvalidArgument(
        "--init: expected 16 comma-separated numbers (a row-major 4x4 matrix) "
        "or 6 (x,y,z,roll,pitch,yaw in metres and degrees), found '" +
        text + "'");
  }
  const std::vector<double> v = parseNumberList(text, 16, "--init");
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i)
    m(i / 4, i % 4) = v[i];
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if (!(r * r.transpose()).isIdentity(1e-6) || r.determinant() < 0.0 ||
      !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw InvalidArgument(
        "--init: the 4x4 matrix is not a rigid transform (rotation block "
        "orthonormal to 1e-6, last row 0,0,0,1)");
  }
  return Pose::fromIsometry(Eigen::Isometry3d(m));
}

nlohmann::ordered_json numberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json resultJson(const MatchResult& r, const ScanMatcherOptions& options) {
  nlohmann::ordered_json j;
  const Eigen::Matrix4d m = r.transform.matrix();
  j["transform"] = nlohmann::ordered_json::array();
  for (int i = 0; i < 16; ++i)
    j["transform"].push_back(m(i / 4, i % 4));
  j["fitness"] = numberOrNull(r.fitness);
  j["converged"] = r.converged;
  j["accepted"] = r.accepted;
  j["reason"] = r.reason;
  j["iterations"] = r.iterations;
  j["inlier_share"] = r.inlier_share;
  const Vector6d p = poseInDegrees(r.transform);
  j["pose"] = {p[0], p[1], p[2], p[3], p[4], p[5]};
  j["covariance"] = nlohmann::ordered_json::array();
  for (int i = 0; i < 36; ++i)
    j["covariance"].push_back(r.covariance(i / 6, i % 6));
  j["method"] = matchMethodName(options.method);
  j["solver"] = matchSolverName(options.solver);
  j["source_points"] = r.source_points;
  j["target_points"] = r.target_points;
  return j;
}

void printText(const MatchResult& r) {
  const Eigen::Matrix4d m = r.transform.matrix();
  const Vector6d p = poseInDegrees(r.transform);
  const Vector6d sigma = r.covariance.diagonal().cwiseSqrt();
  std::cout << "transform (source into target):\n" << std::fixed << std::setprecision(6);
  for (int i = 0; i < 4; ++i) {
    std::cout << " ";
    for (int c = 0; c < 4; ++c)
      std::cout << " " << std::setw(10) << m(i, c);
    std::cout << "\n";
  }
  std::cout << std::setprecision(4) << "pose:       x " << p[0] << ", y " << p[1] << ", z " << p[2]
            << " m; roll " << p[3] << ", pitch " << p[4] << ", yaw " << p[5] << " deg\n"
            << std::scientific << std::setprecision(3) << "sigma:      " << sigma[0] << ", "
            << sigma[1] << ", " << sigma[2] << " m; " << radToDeg(sigma[3]) << ", "
            << radToDeg(sigma[4]) << ", " << radToDeg(sigma[5]) << " deg\n"
            << "fitness:    " << r.fitness << " m^2 (mean squared correspondence distance)\n"
            << std::defaultfloat << std::setprecision(4) << "inliers:    " << r.inlier_share
            << " of " << r.source_points << " source points (target " << r.target_points << ")\n"
            << "converged:  " << (r.converged ? "yes" : "no") << " (" << r.iterations
            << " iterations)\n"
            << "accepted:   " << (r.accepted ? "yes" : "no: " + r.reason) << "\n";
}

int runRegister(const ParsedArgs& args) {
  ScanMatcherOptions options;
  applyMatcherArgs(args, options);
  if (auto d = args.number("max-distance"))
    options.max_correspondence_distance = *d;
  if (auto leaf = args.number("leaf"))
    options.voxel_leaf_size = *leaf;
  if (auto n = args.integer("max-iterations")) {
    if (*n < 1 || *n > 100000)
      throw InvalidArgument("--max-iterations must be 1..100000");
    options.max_iterations = static_cast<int>(*n);
  }
  const Input source = loadInput(args.positional[0]);
  const Input target = loadInput(args.positional[1]);
  const auto init = args.value("init");
  if (!init) {
    for (const Input* input : {&source, &target}) {
      if (input->missing_pose) {
        std::cerr << "pvgrid: note: " << *input->missing_pose
                  << " does not exist: that scan's pose is taken as the identity for the guess "
                     "(--init gives one)\n";
      }
    }
  }
  const Pose guess = init ? parseInit(*init) : Pose::between(target.pose, source.pose);
  const MatchResult result = matchClouds(source.cloud, target.cloud, guess, options);
  if (args.has("json")) {
    std::cout << resultJson(result, options).dump() << "\n";
  } else {
    printText(result);
  }
  return 0;
}

}  // namespace

Command registerCommand() {
  Command c;
  c.name = "register";
  c.summary = "align two clouds (GICP / ICP): transform source into target, fitness, convergence";
  c.usage =
      "SOURCE TARGET [--init T] [--method M] [--max-distance D] [--leaf L] [--max-iterations N] "
      "[--solver S] [--json]";
  c.description =
      "SOURCE and TARGET are any input 'pvgrid info' reads (stop 0 is used) or a 3DTK scanNNN.3d\n"
      "file. Only Hit points are matched, after voxel downsampling (--leaf, default 0.05 m).\n"
      "Without --init the guess is the inputs' relative odometry (3DTK .pose files, dataset\n"
      "odometry; identity for plain clouds). The transform maps source points into the target\n"
      "frame. With --json one object is printed with the keys transform (16 numbers, row-major),\n"
      "fitness (m^2, null without correspondences), converged, accepted, reason, iterations,\n"
      "inlier_share, pose ([x, y, z, roll, pitch, yaw], metres and degrees), covariance (36\n"
      "numbers, row-major, over x, y, z, roll, pitch, yaw as a local perturbation), method,\n"
      "solver, source_points and target_points.";
  c.options = {
      {"init", "T",
       "initial guess: 16 comma-separated numbers (row-major 4x4) or x,y,z,roll,pitch,yaw "
       "(metres, degrees; R = Rz(yaw) Ry(pitch) Rx(roll))"},
      {"max-distance", "D", "maximum correspondence distance in metres (default 0.5)"},
      {"leaf", "L", "voxel downsampling leaf size in metres, 0 = none (default 0.05)"},
      {"max-iterations", "N", "iteration limit (default 50); reaching it means not converged"},
      {"json", "", "print one JSON object instead of text"}};
  for (OptionSpec& o : matcherOptionSpecs())
    c.options.push_back(std::move(o));
  c.min_positional = 2;
  c.max_positional = 2;
  c.run = runRegister;
  return c;
}

}  // namespace pvgrid::cli
