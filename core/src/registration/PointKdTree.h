#pragma once
// Private to core/src/registration: a static 3D k-d tree for the scan matcher's nearest-neighbour
// searches (PCL's KdTreeFLANN opens an OpenMP region per query: about 10 us per search on this
// machine, against well under 1 us here).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace pvgrid::detail {

/// A k-d tree over a fixed set of points (built once, searched from any number of threads).
class PointKdTree {
 public:
  /// Builds the tree over `points` (copied; indices refer to this vector).
  void build(const std::vector<Eigen::Vector3f>& points);
  /// Number of points.
  std::size_t size() const { return order_.size(); }
  /// Index of the point nearest to `query` with a squared distance below `max_squared`, or -1;
  /// its squared distance goes to `squared`. Ties go to the point met first (deterministic).
  int nearest(const Eigen::Vector3f& query, float max_squared, float& squared) const;
  /// The min(k, size()) nearest points of `query`, nearest first: indices and squared
  /// distances (resized). Returns their number.
  int nearestK(const Eigen::Vector3f& query, int k, std::vector<int>& indices,
               std::vector<float>& squared) const;

 private:
  struct Node {
    // Leaf: axis < 0, points [begin, end) of `sorted_`. Inner: children at left, right.
    std::int32_t axis = -1;
    float split = 0.0f;
    std::int32_t begin = 0;
    std::int32_t end = 0;
    std::int32_t left = -1;
    std::int32_t right = -1;
  };
  struct Best;
  struct Item {
    Eigen::Vector3f point;
    std::int32_t index = 0;
  };

  std::int32_t buildNode(std::vector<Item>& items, std::int32_t begin, std::int32_t end);
  void searchNearest(std::int32_t node, const Eigen::Vector3f& q, float& best, int& index) const;
  void searchK(std::int32_t node, const Eigen::Vector3f& q, Best& best) const;

  std::vector<Node> nodes_;
  std::vector<Eigen::Vector3f> sorted_;  // points in leaf order
  std::vector<std::int32_t> order_;      // original index of sorted_[i]
};

}  // namespace pvgrid::detail
