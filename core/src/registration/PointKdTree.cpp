// PointKdTree: median splits on the widest axis, leaves of a few points, depth-first searches
// that visit the nearer child first and skip a far child beyond the current bound.

#include "PointKdTree.h"

#include <algorithm>
#include <limits>

namespace pvgrid::detail {
namespace {

/// Points per leaf: small leaves prune well, larger ones cost fewer nodes.
constexpr std::int32_t kLeafSize = 8;

}  // namespace

/// The k best candidates so far, sorted by squared distance (insertion into a short array).
/// Searches of up to kLocalK neighbours work on arrays of this struct (kept in cache and
/// registers, not behind the caller's vectors), larger ones on the caller's vectors.
struct PointKdTree::Best {
  static constexpr int kLocalK = 32;
  int k = 0;
  int count = 0;
  int* indices = nullptr;
  float* squared = nullptr;
  int local_indices[kLocalK];
  float local_squared[kLocalK];

  float bound() const {
    return count < k ? std::numeric_limits<float>::infinity() : squared[count - 1];
  }
  void offer(int index, float d) {
    if (count == k && !(d < squared[count - 1]))
      return;
    int i = count < k ? count++ : count - 1;
    while (i > 0 && squared[i - 1] > d) {
      squared[i] = squared[i - 1];
      indices[i] = indices[i - 1];
      --i;
    }
    squared[i] = d;
    indices[i] = index;
  }
};

void PointKdTree::build(const std::vector<Eigen::Vector3f>& points) {
  nodes_.clear();
  std::vector<Item> items(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    items[i] = {points[i], static_cast<std::int32_t>(i)};
  if (!items.empty()) {
    nodes_.reserve(4 * items.size() / kLeafSize + 2);
    buildNode(items, 0, static_cast<std::int32_t>(items.size()));
  }
  sorted_.resize(items.size());
  order_.resize(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    sorted_[i] = items[i].point;
    order_[i] = items[i].index;
  }
}

std::int32_t PointKdTree::buildNode(std::vector<Item>& items, std::int32_t begin,
                                    std::int32_t end) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= kLeafSize)
    return id;
  Eigen::Vector3f lo = items[static_cast<std::size_t>(begin)].point;
  Eigen::Vector3f hi = lo;
  for (std::int32_t i = begin + 1; i < end; ++i) {
    lo = lo.cwiseMin(items[static_cast<std::size_t>(i)].point);
    hi = hi.cwiseMax(items[static_cast<std::size_t>(i)].point);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                   [axis](const Item& a, const Item& b) {
                     return a.point[axis] < b.point[axis] ||
                            (a.point[axis] == b.point[axis] && a.index < b.index);
                   });
  const float split = items[static_cast<std::size_t>(mid)].point[axis];
  const std::int32_t left = buildNode(items, begin, mid);
  const std::int32_t right = buildNode(items, mid, end);
  Node& node = nodes_[static_cast<std::size_t>(id)];
  node.axis = axis;
  node.split = split;
  node.left = left;
  node.right = right;
  return id;
}

int PointKdTree::nearest(const Eigen::Vector3f& query, float max_squared, float& squared) const {
  int index = -1;
  float best = max_squared;
  if (!nodes_.empty())
    searchNearest(0, query, best, index);
  squared = best;
  return index < 0 ? -1 : order_[static_cast<std::size_t>(index)];
}

void PointKdTree::searchNearest(std::int32_t id, const Eigen::Vector3f& q, float& best,
                                int& index) const {
  const Node& node = nodes_[static_cast<std::size_t>(id)];
  if (node.axis < 0) {
    for (std::int32_t i = node.begin; i < node.end; ++i) {
      const float d = (sorted_[static_cast<std::size_t>(i)] - q).squaredNorm();
      if (d < best) {
        best = d;
        index = i;
      }
    }
    return;
  }
  const float diff = q[node.axis] - node.split;
  const std::int32_t near = diff < 0.0f ? node.left : node.right;
  const std::int32_t far = diff < 0.0f ? node.right : node.left;
  searchNearest(near, q, best, index);
  if (diff * diff < best)
    searchNearest(far, q, best, index);
}

int PointKdTree::nearestK(const Eigen::Vector3f& query, int k, std::vector<int>& indices,
                          std::vector<float>& squared) const {
  k = std::min<int>(k, static_cast<int>(size()));
  indices.resize(static_cast<std::size_t>(std::max(k, 0)));
  squared.resize(indices.size());
  if (k <= 0)
    return 0;
  Best best;
  best.k = k;
  const bool local = k <= Best::kLocalK;
  best.indices = local ? best.local_indices : indices.data();
  best.squared = local ? best.local_squared : squared.data();
  searchK(0, query, best);
  for (int i = 0; i < best.count; ++i) {
    indices[static_cast<std::size_t>(i)] = order_[static_cast<std::size_t>(best.indices[i])];
    squared[static_cast<std::size_t>(i)] = best.squared[i];
  }
  return best.count;
}

void PointKdTree::searchK(std::int32_t id, const Eigen::Vector3f& q, Best& best) const {
  const Node& node = nodes_[static_cast<std::size_t>(id)];
  if (node.axis < 0) {
    for (std::int32_t i = node.begin; i < node.end; ++i)
      best.offer(i, (sorted_[static_cast<std::size_t>(i)] - q).squaredNorm());
    return;
  }
  const float diff = q[node.axis] - node.split;
  const std::int32_t near = diff < 0.0f ? node.left : node.right;
  const std::int32_t far = diff < 0.0f ? node.right : node.left;
  searchK(near, q, best);
  if (diff * diff < best.bound())
    searchK(far, q, best);
}

}  // namespace pvgrid::detail
