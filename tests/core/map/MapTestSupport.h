#pragma once
/// \file MapTestSupport.h
/// Shared helpers of the voxel-grid tests: a tiny 3DTK scan reader (cm -> m,
/// (x, y, z) -> (z, -x, y), r < 15 cm dropped, r > 3270 cm as NoReturn), random sweeps, OctoMap
/// conversion and cell-by-cell comparisons.

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <octomap/OcTree.h>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid::test {

/// Hit beams from `origin` in `attempts` random directions (a uniform point of [-1, 1]^3,
/// normalised; the few within 1e-3 of the centre are skipped), each ending at range(rng) metres.
template <class Rng, class Range>
Cloud randomSweep(const Eigen::Vector3f& origin, int attempts, Rng& rng, Range&& range) {
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Cloud c;
  for (int i = 0; i < attempts; ++i) {
    const Eigen::Vector3f d(unit(rng), unit(rng), unit(rng));
    if (d.norm() > 1e-3f)
      c.add(origin + d.normalized() * range(rng), origin, BeamKind::Hit);
  }
  return c;
}

/// The scanner-frame cloud of a 3DTK scanNNN.3d (all origins 0); empty when unreadable.
inline Cloud readThreeDtkScanInline(const std::string& path) {
  Cloud cloud;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    double x = 0, y = 0, z = 0;
    if (!(in >> x >> y >> z))
      continue;
    const double r = std::sqrt(x * x + y * y + z * z);
    if (r < 15.0)
      continue;
    const BeamKind kind = r > 3270.0 ? BeamKind::NoReturn : BeamKind::Hit;
    cloud.add(Eigen::Vector3f(float(z / 100.0), float(-x / 100.0), float(y / 100.0)),
              Eigen::Vector3f::Zero(), kind);
  }
  return cloud;
}

/// The Hit beams of a cloud as an OctoMap point cloud.
inline octomap::Pointcloud octomapHits(const Cloud& cloud) {
  octomap::Pointcloud pc;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (cloud.kinds[i] == BeamKind::Hit) {
      pc.push_back(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z());
    }
  }
  return pc;
}

/// pvgrid key of an OctoMap key (OctoMap adds 2^15 on every axis).
inline VoxelKey fromOctomapKey(const octomap::OcTreeKey& k) {
  return {int(k[0]) - 32768, int(k[1]) - 32768, int(k[2]) - 32768};
}

/// Agreement of a grid with an OcTree, cell by cell (pruned leaves expanded).
struct OctomapAgreement {
  std::size_t octomap_occupied = 0;
  std::size_t octomap_free = 0;
  std::size_t pvgrid_occupied = 0;
  std::size_t pvgrid_free = 0;
  std::size_t same_state = 0;
  std::size_t same_log_odds = 0;
  std::size_t union_cells = 0;
  double ratio() const { return union_cells ? double(same_state) / double(union_cells) : 1.0; }
};

/// Compares every cell of `grid` with `tree`.
inline OctomapAgreement compareWithOctomap(const VoxelGrid& grid, const octomap::OcTree& tree) {
  OctomapAgreement a;
  const CellCounts counts = grid.counts();
  a.pvgrid_occupied = counts.occupied;
  a.pvgrid_free = counts.free;
  std::size_t both = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const bool occupied = tree.isNodeOccupied(*it);
    const float value = it->getLogOdds();
    const int n = 1 << (tree.getTreeDepth() - it.getDepth());
    const octomap::OcTreeKey first =
        tree.coordToKey(it.getCoordinate() -
                        octomap::point3d(1, 1, 1) * float((n - 1) * 0.5 * tree.getResolution()));
    for (int dz = 0; dz < n; ++dz) {
      for (int dy = 0; dy < n; ++dy) {
        for (int dx = 0; dx < n; ++dx) {
          const VoxelKey key = fromOctomapKey(first) + VoxelKey{dx, dy, dz};
          (occupied ? a.octomap_occupied : a.octomap_free) += 1;
          const CellView cell = grid.cell(key);
          if (!cell.observed)
            continue;
          ++both;
          if ((grid.stateOfLogOdds(cell.log_odds) == CellState::Occupied) == occupied) {
            ++a.same_state;
          }
          if (std::memcmp(&cell.log_odds, &value, sizeof(float)) == 0)
            ++a.same_log_odds;
        }
      }
    }
  }
  a.union_cells = a.octomap_occupied + a.octomap_free + counts.observed() - both;
  return a;
}

/// True when both grids hold the same observed cells with bitwise equal log-odds.
inline bool sameCells(const VoxelGrid& a, const VoxelGrid& b) {
  if (a.counts().observed() != b.counts().observed())
    return false;
  bool same = true;
  a.forEachCell([&](const VoxelKey& key, float l) {
    const CellView c = b.cell(key);
    if (!c.observed || std::memcmp(&c.log_odds, &l, sizeof(float)) != 0)
      same = false;
  });
  return same;
}

}  // namespace pvgrid::test
