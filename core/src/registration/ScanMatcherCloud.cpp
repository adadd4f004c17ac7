// Hit points, voxel-grid downsampling, the search tree and the local planes (PCA normals, GICP
// covariances) of the scan matcher.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <thread>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "../map/Parallel.h"
#include "ScanMatcherDetail.h"

namespace pvgrid::detail {
namespace {

/// PCL's gicp_epsilon: the variance of a GICP covariance across its plane (the in-plane ones
/// are 1).
constexpr double kGicpEpsilon = 0.001;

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

std::vector<Eigen::Vector3f> downsampledHits(const Cloud& cloud, double leaf) {
  std::vector<Eigen::Vector3f> out;
  if (leaf <= 0.0) {
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (cloud.kinds[i] == BeamKind::Hit && cloud.points[i].allFinite())
        out.push_back(cloud.points[i]);
    }
    return out;
  }
  std::unordered_map<std::uint64_t, std::size_t> slot_of;
  slot_of.reserve(cloud.size() / 4 + 16);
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
  out.reserve(voxels.size());
  for (const VoxelSum& v : voxels)
    out.push_back((v.sum / v.count).cast<float>());
  return out;
}

PclCloud::Ptr toPcl(const std::vector<Eigen::Vector3f>& points) {
  PclCloud::Ptr out(new PclCloud);
  out->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    (*out)[i].getVector3fMap() = points[i];
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

void SearchTree::setInputCloud(const PclCloud::ConstPtr& cloud) {
  std::vector<Eigen::Vector3f> points(cloud->size());
  for (std::size_t i = 0; i < cloud->size(); ++i)
    points[i] = (*cloud)[i].getVector3fMap();
  tree_.build(points);
}

int SearchTree::nearestKSearch(const pcl::PointXYZ& query, int k, pcl::Indices& indices,
                               std::vector<float>& squared) const {
  const Eigen::Vector3f q = query.getVector3fMap();
  if (k == 1) {
    float d = 0.0f;
    const int i = tree_.nearest(q, std::numeric_limits<float>::infinity(), d);
    if (i < 0) {
      indices.clear();
      squared.clear();
      return 0;
    }
    indices.assign(1, i);
    squared.assign(1, d);
    return 1;
  }
  std::vector<int> found;
  const int n = tree_.nearestK(q, k, found, squared);
  indices.assign(found.begin(), found.end());
  return n;
}

int matchThreads(const ScanMatcherOptions& options, std::size_t points) {
  if (points < 2000)
    return 1;
  if (options.threads > 0)
    return options.threads;
  return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
}

PreparedCloud::PreparedCloud(std::vector<Eigen::Vector3f> points, int neighbours)
    : points_(std::move(points)), neighbours_(neighbours) {
  tree_.build(points_);
  normals_.assign(points_.size(), Eigen::Vector3f::Zero());
  // Left uninitialised (Eigen's default constructor): computePlane writes each one it computes,
  // and only computed ones are read; the pages of a large target's unused ones are never touched.
  covariances_.resize(points_.size());
  computed_.assign(points_.size(), 0);
}

const PclCloud::Ptr& PreparedCloud::pcl() const {
  if (!pcl_)
    pcl_ = toPcl(points_);
  return pcl_;
}

void PreparedCloud::computePlane(std::size_t i, std::vector<int>& indices,
                                 std::vector<float>& squared) {
  computed_[i] = 1;
  covariances_[i].setIdentity();
  const int found = tree_.tree().nearestK(points_[i], neighbours_, indices, squared);
  if (found < 3)
    return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int j = 0; j < found; ++j)
    mean += points_[static_cast<std::size_t>(indices[j])].cast<double>();
  mean /= found;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int j = 0; j < found; ++j) {
    const Eigen::Vector3d d = points_[static_cast<std::size_t>(indices[j])].cast<double>() - mean;
    scatter += d * d.transpose();
  }
  // The closed form (computeDirect) is several times faster than the iterative solver and
  // accurate enough for a plane's axes.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(scatter);
  const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
  const Eigen::Matrix3d& u = solver.eigenvectors();
  // GICP (PCL's GeneralizedIterativeClosestPoint::computeCovariances): unit variance in the
  // plane, gicp_epsilon across it.
  covariances_[i] = u * Eigen::Vector3d(kGicpEpsilon, 1.0, 1.0).asDiagonal() * u.transpose();
  // A line (one scan line of a distant surface, or a single point) has no plane: the middle
  // eigenvalue must be at least a tenth of the largest.
  if (found < 5 || !(lambda[1] > 0.1 * lambda[2]) || !(lambda[2] > 0.0))
    return;
  normals_[i] = u.col(0).normalized().cast<float>();
}

void PreparedCloud::ensurePlanes(const std::vector<int>& indices, int threads) {
  std::vector<int> missing;
  for (int i : indices) {
    if (i >= 0 && !computed_[static_cast<std::size_t>(i)]) {
      computed_[static_cast<std::size_t>(i)] = 2;  // queued (duplicates skipped)
      missing.push_back(i);
    }
  }
  if (missing.size() < 500)
    threads = 1;
  runParallel(threads, [&](int t) {
    std::size_t begin = 0, end = 0;
    shareOf(missing.size(), threads, t, begin, end);
    std::vector<int> nn;
    std::vector<float> d2;
    for (std::size_t j = begin; j < end; ++j)
      computePlane(static_cast<std::size_t>(missing[j]), nn, d2);
  });
}

void PreparedCloud::ensureAllPlanes(int threads) {
  std::vector<int> all(points_.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = static_cast<int>(i);
  ensurePlanes(all, threads);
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
