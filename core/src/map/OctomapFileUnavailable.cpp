/// \file OctomapFileUnavailable.cpp
/// OctoMap interchange when pvgrid is built without liboctomap (PVGRID_WITH_OCTOMAP=OFF).

#include "pvgrid/Error.h"
#include "pvgrid/map/OctomapFile.h"

namespace pvgrid {
namespace {

[[noreturn]] void unavailable(const std::string& path) {
  throw Error("cannot read or write the OctoMap file '" + path +
              "': pvgrid was built without OctoMap (configure with -DPVGRID_WITH_OCTOMAP=ON)");
}

}  // namespace

bool octomapSupported() {
  return false;
}

void writeOctomapBt(const VoxelGrid&, const std::string& path) {
  unavailable(path);
}

void writeOctomapOt(const VoxelGrid&, const std::string& path) {
  unavailable(path);
}

VoxelGrid readOctomap(const std::string& path, const OctomapReadOptions&) {
  unavailable(path);
}

}  // namespace pvgrid
