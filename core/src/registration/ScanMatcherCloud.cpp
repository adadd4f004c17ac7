// Hit points to PCL, voxel-grid downsampling and PCA normals for the scan matcher.

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "ScanMatcherDetail.h"

namespace pvgrid::detail {
namespace {

struct VoxelSum {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
};

std::uint64_t voxelKey(const Eigen::Vector3f& p, double leaf) {
  // 21 bits per axis: +-1e6 voxels around the origin, far beyond any laser's range.
  const auto axis = [&](float v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / leaf)) + (1 << 20)) &
           0x1FFFFF;
  };
  return axis(p.x()) | (axis(p.y()) << 21) | (axis(p.z()) << 42);
}

}  // namespace

PclCloud::Ptr downsampledHits(const Cloud& cloud, double leaf) {
  PclCloud::Ptr out(new PclCloud);
  if (leaf <= 0.0) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kinds[i] != BeamKind::Hit || !cloud.points[i].allFinite())
        continue;
      out->push_back(pcl::PointXYZ(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()));
    }
  } else {
    std::unordered_map<std::uint64_t, std::size_t> slot_of;
    std::vector<VoxelSum> voxels;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kinds[i] != BeamKind::Hit || !cloud.points[i].allFinite())
        continue;
      const auto [it, inserted] = slot_of.emplace(voxelKey(cloud.points[i], leaf), voxels.size());
      if (inserted)
        voxels.emplace_back();
      VoxelSum& v = voxels[it->second];
      v.sum += cloud.points[i].cast<double>();
      ++v.count;
    }
    out->reserve(voxels.size());
    for (const VoxelSum& v : voxels) {
      const Eigen::Vector3f c = (v.sum / v.count).cast<float>();
      out->push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
    }
  }
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

std::vector<Eigen::Vector3f> estimateNormals(const PclCloud& cloud, const PclTree& tree,
                                             int neighbours) {
  std::vector<Eigen::Vector3f> normals(cloud.size(), Eigen::Vector3f::Zero());
  pcl::Indices indices;
  std::vector<float> distances;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const int found = tree.nearestKSearch(cloud[i], neighbours, indices, distances);
    if (found < 5)
      continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j = 0; j < found; ++j)
      mean += cloud[indices[j]].getVector3fMap().cast<double>();
    mean /= found;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (int j = 0; j < found; ++j) {
      const Eigen::Vector3d d = cloud[indices[j]].getVector3fMap().cast<double>() - mean;
      scatter += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
    const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
    // A line (one scan line of a distant surface, or a single point) has no plane: the middle
    // eigenvalue must be at least a tenth of the largest.
    if (!(lambda[1] > 0.1 * lambda[2]) || !(lambda[2] > 0.0))
      continue;
    normals[i] = solver.eigenvectors().col(0).normalized().cast<float>();
  }
  return normals;
}

PclNormalCloud::Ptr withNormals(const PclCloud& cloud, const std::vector<Eigen::Vector3f>& normals,
                                bool valid_only) {
  PclNormalCloud::Ptr out(new PclNormalCloud);
  out->reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (valid_only && normals[i].isZero())
      continue;
    pcl::PointNormal p;
    p.getVector3fMap() = cloud[i].getVector3fMap();
    p.getNormalVector3fMap() = normals[i];
    p.curvature = 0.0f;
    out->push_back(p);
  }
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

}  // namespace pvgrid::detail
