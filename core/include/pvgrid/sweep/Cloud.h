#pragma once
/// \file Cloud.h
/// A point cloud that remembers where each beam came from: the input of ray casting.

#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/pose/Pose.h"
#include "pvgrid/sweep/SensorModel.h"

namespace pvgrid {

/// An axis-aligned box; empty when min > max.
struct Aabb {
  /// Lower corner.
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  /// Upper corner.
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  /// True when nothing was added.
  bool isEmpty() const { return (min.array() > max.array()).any(); }
  /// Grows the box to contain `p`.
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  /// Grows the box to contain `other`.
  void extend(const Aabb& other) {
    if (!other.isEmpty()) {
      extend(other.min);
      extend(other.max);
    }
  }
  /// True when `p` lies inside or on the boundary.
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

/// Beams as end points with their ray origins (structure of arrays, float storage).
/// For a NoReturn beam the end point lies at range_max along the beam: free space only.
struct Cloud {
  /// End points, metres.
  std::vector<Eigen::Vector3f> points;
  /// Ray origin of each beam (the optical centre at the beam's time).
  std::vector<Eigen::Vector3f> origins;
  /// What each beam is (Hit or NoReturn; Invalid beams are never stored).
  std::vector<BeamKind> kinds;
  /// Intensity per beam, or empty.
  std::vector<float> intensities;
  /// Stop index per beam, or empty (filled when clouds of several stops are merged).
  std::vector<int> stop_indices;

  /// Number of beams (hits and no-returns).
  std::size_t size() const { return points.size(); }
  /// True when there is no beam.
  bool empty() const { return points.empty(); }
  /// Number of Hit beams: the "points" of the cloud.
  std::size_t hitCount() const;
  /// Number of NoReturn beams.
  std::size_t noReturnCount() const { return size() - hitCount(); }
  /// Appends one beam.
  void add(const Eigen::Vector3f& point, const Eigen::Vector3f& origin, BeamKind kind,
           float intensity = 0.0f, bool with_intensity = false);
  /// Reserves room for n beams.
  void reserve(std::size_t n);
  /// Bounds of the Hit points.
  Aabb hitBounds() const;
  /// The same beams with points and origins transformed by `pose`.
  Cloud transformed(const Pose& pose) const;
  /// Appends all beams of `other`, tagging them with `stop` when stop >= 0.
  void append(const Cloud& other, int stop = -1);
};

}  // namespace pvgrid
