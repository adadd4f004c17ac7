#include "MapInput.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <vector>

#include "pvgrid/Error.h"
#include "pvgrid/map/MapFiles.h"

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

std::string requireMapFormat(const std::string& path, const std::string& option) {
  const std::string format = pvgrid::mapFormatOf(path);
  if (format.empty())
    throw InvalidArgument(option + ": '" + path + "' must end in .pvg, .bt or .ot");
  return format;
}

}  // namespace pvgrid::cli
