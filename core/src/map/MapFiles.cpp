#include "pvgrid/map/MapFiles.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "pvgrid/Error.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"

namespace pvgrid {

std::string mapFormatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".pvg" || ext == ".bt" || ext == ".ot")
    return ext.substr(1);
  return {};
}

bool isMapFile(const std::string& path) {
  return !mapFormatOf(path).empty();
}

VoxelGrid readMapFile(const std::string& path) {
  const std::string format = mapFormatOf(path);
  if (format == "pvg")
    return loadMap(path);
  if (format == "bt" || format == "ot")
    return readOctomap(path);
  throw InvalidArgument("'" + path + "' is no map file (expected .pvg, .bt or .ot)");
}

}  // namespace pvgrid
