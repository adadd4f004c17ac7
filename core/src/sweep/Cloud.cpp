#include "pvgrid/sweep/Cloud.h"

#include <algorithm>

namespace pvgrid {

std::size_t Cloud::hitCount() const {
  return static_cast<std::size_t>(std::count(kinds.begin(), kinds.end(), BeamKind::Hit));
}

void Cloud::add(const Eigen::Vector3f& point, const Eigen::Vector3f& origin, BeamKind kind,
                float intensity, bool with_intensity) {
  points.push_back(point);
  origins.push_back(origin);
  kinds.push_back(kind);
  if (with_intensity)
    intensities.push_back(intensity);
}

void Cloud::reserve(std::size_t n) {
  points.reserve(n);
  origins.reserve(n);
  kinds.reserve(n);
}

Aabb Cloud::hitBounds() const {
  Aabb box;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (kinds[i] == BeamKind::Hit)
      box.extend(points[i].cast<double>());
  }
  return box;
}

Cloud Cloud::transformed(const Pose& pose) const {
  Cloud out = *this;
  const Eigen::Matrix3f r = pose.orientation.toRotationMatrix().cast<float>();
  const Eigen::Vector3f t = pose.position.cast<float>();
  for (auto& p : out.points)
    p = r * p + t;
  for (auto& o : out.origins)
    o = r * o + t;
  return out;
}

void Cloud::append(const Cloud& other, int stop) {
  const bool tag = stop >= 0 || !stop_indices.empty() || !other.stop_indices.empty();
  if (tag && stop_indices.size() < points.size())
    stop_indices.resize(points.size(), -1);
  const bool keep_intensity = intensities.size() == points.size() &&
                              other.intensities.size() == other.points.size() &&
                              (!intensities.empty() || empty());
  points.insert(points.end(), other.points.begin(), other.points.end());
  origins.insert(origins.end(), other.origins.begin(), other.origins.end());
  kinds.insert(kinds.end(), other.kinds.begin(), other.kinds.end());
  if (keep_intensity) {
    intensities.insert(intensities.end(), other.intensities.begin(), other.intensities.end());
  } else {
    intensities.clear();
  }
  if (tag) {
    if (stop >= 0 || other.stop_indices.empty()) {
      stop_indices.resize(points.size(), stop);
    } else {
      stop_indices.insert(stop_indices.end(), other.stop_indices.begin(), other.stop_indices.end());
    }
  }
}

}  // namespace pvgrid
