#pragma once
/// \file MapFileTestSupport.h
/// Helpers shared by the map file tests (TestMapFiles: .pvg; TestOctomapFiles: .bt / .ot): a
/// small synthetic grid, cells by state, file bytes.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "TestData.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::test::mapfiles {

/// A file's bytes.
using Bytes = std::vector<unsigned char>;
/// A set of cells.
using KeySet = std::set<VoxelKey>;

/// `count` rays from `origin` to points on a sphere of radius 2-3 m; every 17th a no-return.
inline Cloud syntheticCloud(const Eigen::Vector3f& origin, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::uniform_real_distribution<float> r(2.0f, 3.0f);
  Cloud cloud;
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3f d(u(rng), u(rng), 0.5f * u(rng));
    d.normalize();
    cloud.origins.push_back(origin);
    cloud.points.push_back(origin + r(rng) * d);
    cloud.kinds.push_back(i % 17 == 0 ? BeamKind::NoReturn : BeamKind::Hit);
  }
  return cloud;
}

/// A grid from three sweeps of a few hundred rays each.
inline VoxelGrid syntheticGrid(const OccupancyOptions& options = {}) {
  VoxelGrid grid(options);
  grid.integrate(syntheticCloud({0.1f, 0.2f, 0.3f}, 400, 1), 0);
  grid.integrate(syntheticCloud({0.4f, -0.3f, 0.2f}, 400, 2), 1);
  grid.integrate(syntheticCloud({0.1f, 0.2f, 0.3f}, 300, 3), 2);
  return grid;
}

/// The cells of `grid` in `state`.
inline KeySet cellsInState(const VoxelGrid& grid, CellState state) {
  KeySet keys;
  grid.forEachCell([&](const VoxelKey& k, float l) {
    if (grid.stateOfLogOdds(l) == state)
      keys.insert(k);
  });
  return keys;
}

/// The bytes of file `path` (empty when unreadable).
inline Bytes readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes `bytes` to `path`, replacing it.
inline void writeBytes(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

/// A fresh temporary folder for test `name`.
inline std::string tempDir(const char* name) {
  return test::temporaryDirectory(name);
}

}  // namespace pvgrid::test::mapfiles
