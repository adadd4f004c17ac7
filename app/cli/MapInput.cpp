#include "MapInput.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "pvgrid/Error.h"

namespace pvgrid::cli {

PoseSource odometryPoseSource(const Dataset& dataset) {
  return [&dataset](std::size_t k) { return dataset.odometryPose(k); };
}

std::optional<Eigen::Vector3f> cloudOriginOption(const ParsedArgs& args, const Dataset& dataset) {
  const std::optional<std::string> text = args.value("origin");
  if (!text)
    return std::nullopt;
  if (dataset.kind != DatasetKind::Cloud) {
    throw InvalidArgument("--origin applies to a single cloud only; '" + dataset.source +
                          "' is a " + datasetKindName(dataset.kind) +
                          " whose beams carry their origins");
  }
  const std::vector<double> v = parseNumberList(*text, 3, "--origin");
  return Eigen::Vector3f(static_cast<float>(v[0]), static_cast<float>(v[1]),
                         static_cast<float>(v[2]));
}

Cloud worldCloud(const Dataset& dataset, std::size_t k, const PoseSource& poses,
                 const std::optional<Eigen::Vector3f>& cloud_origin) {
  Cloud cloud = dataset.stopCloud(k);
  if (cloud_origin)
    std::fill(cloud.origins.begin(), cloud.origins.end(), *cloud_origin);
  return cloud.transformed(poses(k));
}

std::string mapFormatOf(const std::string& path, const std::string& option) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".pvg" || extension == ".bt" || extension == ".ot")
    return extension.substr(1);
  throw InvalidArgument(option + ": '" + path + "' must end in .pvg, .bt or .ot");
}

}  // namespace pvgrid::cli
