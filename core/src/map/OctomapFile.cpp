/// \file OctomapFile.cpp
/// OctoMap .bt / .ot through liboctomap. The only file of pvgrid that includes OctoMap headers;
/// compiled only when PVGRID_WITH_OCTOMAP is on (OctomapFileUnavailable.cpp otherwise).

#include "pvgrid/map/OctomapFile.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <streambuf>

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include "../io/FileBytes.h"
#include "GridRestore.h"
#include "OctomapScan.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid {
namespace {

using detail::kOctomapDepth;
using detail::kOctomapKeyOffset;

/// Throws InvalidArgument unless every observed cell has an OctoMap key.
void checkKeyRange(const VoxelGrid& grid) {
  const CellBox box = grid.bounds();
  if (box.isEmpty())
    return;
  for (int axis = 0; axis < 3; ++axis) {
    if (box.min[axis] < -kOctomapKeyOffset || box.max[axis] > kOctomapKeyOffset - 1) {
      const double reach = kOctomapKeyOffset * grid.resolution();
      throw InvalidArgument("the map does not fit into an OctoMap tree: cell indices along axis " +
                            std::to_string(axis) + " reach " + std::to_string(box.min[axis]) +
                            " .. " + std::to_string(box.max[axis]) +
                            ", OctoMap holds -32768 .. 32767 (+-" + std::to_string(reach) +
                            " m at this resolution)");
    }
  }
}

octomap::OcTreeKey octomapKeyOf(const VoxelKey& key) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(key.x + kOctomapKeyOffset),
                            static_cast<octomap::key_type>(key.y + kOctomapKeyOffset),
                            static_cast<octomap::key_type>(key.z + kOctomapKeyOffset));
}

/// An OcTree holding every observed cell at full depth: its log-odds, or (maximum likelihood)
/// the clamping bound of its state; inner nodes updated to the maximum of their children.
std::unique_ptr<octomap::OcTree> buildTree(const VoxelGrid& grid, bool max_likelihood) {
  checkKeyRange(grid);
  auto tree = std::make_unique<octomap::OcTree>(grid.resolution());
  tree->setClampingThresMin(grid.options().clamp_min);
  tree->setClampingThresMax(grid.options().clamp_max);
  const float occupied = tree->getClampingThresMaxLog();
  const float free = tree->getClampingThresMinLog();
  grid.forEachCell([&](const VoxelKey& key, float log_odds) {
    float value = log_odds;
    if (max_likelihood)
      value = grid.stateOfLogOdds(log_odds) == CellState::Occupied ? occupied : free;
    tree->setNodeValue(octomapKeyOf(key), value, true);
  });
  tree->updateInnerOccupancy();
  return tree;
}

/// Default options at `resolution`, clamping bounds widened to hold [min_l, max_l].
OccupancyOptions optionsFor(double resolution, float min_l, float max_l) {
  OccupancyOptions o;
  o.resolution = resolution;
  if (min_l < logOddsOf(o.clamp_min)) {
    double p = probabilityOf(min_l);
    for (int i = 0; i < 64 && p > 0.0 && logOddsOf(p) > min_l; ++i)
      p = std::nextafter(p, 0.0);
    if (p > 0.0 && logOddsOf(p) <= min_l)
      o.clamp_min = p;
  }
  if (max_l > logOddsOf(o.clamp_max)) {
    double p = probabilityOf(max_l);
    for (int i = 0; i < 64 && p < 1.0 && logOddsOf(p) < max_l; ++i)
      p = std::nextafter(p, 1.0);
    if (p < 1.0 && logOddsOf(p) >= max_l)
      o.clamp_max = p;
  }
  return o;
}

/// Silences liboctomap's progress messages ("Reading octree type OcTree", "Done (N nodes)" on
/// std::cerr, " done." on std::clog) while it reads or writes: pvgrid reports its own errors,
/// and its output stays its own. (Other threads' output to these streams in that time is
/// dropped too; the core itself never writes to them.)
class QuietOctomap {
 public:
  QuietOctomap()
      : saved_err_(std::cerr.rdbuf(&null_)),
        saved_log_(std::clog.rdbuf(&null_)),
        saved_out_(std::cout.rdbuf(&null_)) {}
  ~QuietOctomap() {
    std::cerr.rdbuf(saved_err_);
    std::clog.rdbuf(saved_log_);
    std::cout.rdbuf(saved_out_);
  }
  QuietOctomap(const QuietOctomap&) = delete;
  QuietOctomap& operator=(const QuietOctomap&) = delete;

 private:
  struct NullBuffer : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
  };
  NullBuffer null_;
  std::streambuf* saved_err_;
  std::streambuf* saved_log_;
  std::streambuf* saved_out_;
};

std::unique_ptr<octomap::OcTree> readTree(const std::string& path, const std::string& data,
                                          const detail::OctomapFileInfo& info) {
  std::istringstream in(data, std::ios::in | std::ios::binary);
  const QuietOctomap quiet;
  if (info.binary) {
    auto tree = std::make_unique<octomap::OcTree>(info.resolution);
    if (!tree->readBinary(in))
      throw ParseError(path, 0, 0, "an OctoMap binary tree", "one liboctomap refused");
    return tree;
  }
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
  auto* octree = dynamic_cast<octomap::OcTree*>(tree.get());
  if (octree == nullptr)
    throw ParseError(path, 0, 0, "an OctoMap OcTree", "one liboctomap refused");
  tree.release();
  return std::unique_ptr<octomap::OcTree>(octree);
}

}  // namespace

namespace {

bool writeOctomapBinary(octomap::OcTree& tree, std::ostream& out) {
  // OcTree::writeBinary, without the " done." that liboctomap prints to stderr: the same
  // maximum-likelihood values and pruning, the same header, then the tree's own data writer.
  tree.toMaxLikelihood();
  tree.prune();
  out << "# Octomap OcTree binary file\n"
      << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\n"
      << "size " << tree.size() << "\n"
      << "res " << tree.getResolution() << "\n"
      << "data\n";
  tree.writeBinaryData(out);
  return out.good();
}

}  // namespace

bool octomapSupported() {
  return true;
}

void writeOctomapBt(const VoxelGrid& grid, const std::string& path) {
  const QuietOctomap quiet;
  std::unique_ptr<octomap::OcTree> tree = buildTree(grid, true);
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        if (!writeOctomapBinary(*tree, out))
          throw FileError(path, "write", "liboctomap could not write the tree");
      },
      true);
}

void writeOctomapOt(const VoxelGrid& grid, const std::string& path) {
  const QuietOctomap quiet;
  std::unique_ptr<octomap::OcTree> tree = buildTree(grid, false);
  tree->prune();  // merges only 8 leaf siblings of equal log-odds: no information lost
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        if (!tree->write(out))
          throw FileError(path, "write", "liboctomap could not write the tree");
      },
      true);
}

VoxelGrid readOctomap(const std::string& path, const OctomapReadOptions& options) {
  const std::string data = io::readFileBytes(path);
  const detail::OctomapFileInfo info = detail::scanOctomapFile(path, data, options.max_cells);
  std::unique_ptr<octomap::OcTree> tree = readTree(path, data, info);
  VoxelGrid grid(optionsFor(tree->getResolution(), info.min_leaf_log_odds, info.max_leaf_log_odds));
  // Leaves come depth first, so the cells of one 8^3 block (a depth-13 subtree) arrive together.
  detail::BlockRestorer restorer(grid);
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    // A leaf at depth d is an aligned cube of s = 2^(16 - d) cells per axis; its key is the
    // cell at the cube's minimum corner plus s / 2.
    const int edge = 1 << (kOctomapDepth - static_cast<int>(it.getDepth()));
    const octomap::OcTreeKey key = it.getKey();
    const VoxelKey first{key[0] - (edge >> 1) - kOctomapKeyOffset,
                         key[1] - (edge >> 1) - kOctomapKeyOffset,
                         key[2] - (edge >> 1) - kOctomapKeyOffset};
    const float log_odds = it->getLogOdds();
    for (int z = 0; z < edge; ++z) {
      for (int y = 0; y < edge; ++y) {
        for (int x = 0; x < edge; ++x)
          restorer.set({first.x + x, first.y + y, first.z + z}, log_odds);
      }
    }
  }
  restorer.flush();
  return grid;
}

}  // namespace pvgrid
