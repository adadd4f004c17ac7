#include "pvgrid/analysis/SurfaceVoxels.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// Samples are moved this share of a cell off the surface and its edges (see the header).
constexpr double kNudgeCells = 1e-6;

/// A parallelogram corner + s * e1 + t * e2, s, t in [0, 1], seen from the side of `seen`.
struct Face {
  Eigen::Vector3d corner;
  Eigen::Vector3d e1;
  Eigen::Vector3d e2;
  /// Unit normal pointing to the side the surface is seen from.
  Eigen::Vector3d seen = Eigen::Vector3d::Zero();
};

/// The six faces of the box with corners c[0..7] (bit 0: +x, bit 1: +y, bit 2: +z).
/// `outside` = +1: seen from outside the box (an obstacle); -1: from inside (the room).
void addBoxFaces(const Eigen::Vector3d c[8], double outside, std::vector<Face>& faces) {
  const Eigen::Vector3d ax = (c[1] - c[0]).normalized(), ay = (c[2] - c[0]).normalized(),
                        az = (c[4] - c[0]).normalized();
  faces.push_back({c[0], c[2] - c[0], c[4] - c[0], -outside * ax});  // -x
  faces.push_back({c[1], c[3] - c[1], c[5] - c[1], outside * ax});   // +x
  faces.push_back({c[0], c[1] - c[0], c[4] - c[0], -outside * ay});  // -y
  faces.push_back({c[2], c[3] - c[2], c[6] - c[2], outside * ay});   // +y
  faces.push_back({c[0], c[1] - c[0], c[2] - c[0], -outside * az});  // -z
  faces.push_back({c[4], c[5] - c[4], c[6] - c[4], outside * az});   // +z
}

std::vector<Face> sceneFaces(const Scene& scene, const SurfaceVoxelOptions& options) {
  std::vector<Face> faces;
  Eigen::Vector3d c[8];
  if (options.include_room && scene.room && !scene.room->isEmpty()) {
    const Aabb& r = *scene.room;
    for (int k = 0; k < 8; ++k)
      c[k] = Eigen::Vector3d((k & 1) ? r.max.x() : r.min.x(), (k & 2) ? r.max.y() : r.min.y(),
                             (k & 4) ? r.max.z() : r.min.z());
    addBoxFaces(c, -1.0, faces);
  }
  if (options.include_boxes) {
    for (const SceneBox& box : scene.boxes) {
      const Eigen::Matrix3d rot = Eigen::AngleAxisd(box.yaw, Eigen::Vector3d::UnitZ()).matrix();
      const Eigen::Vector3d half = 0.5 * box.size;
      for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d local((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                                    (k & 4) ? half.z() : -half.z());
        c[k] = box.center + rot * local;
      }
      addBoxFaces(c, 1.0, faces);
    }
  }
  return faces;
}

}  // namespace

std::vector<VoxelKey> voxelizeSceneSurfaces(const Scene& scene, double resolution,
                                            const SurfaceVoxelOptions& options) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InvalidArgument("surface voxels: resolution must be > 0");
  if (!(options.sample_fraction > 0.0 && options.sample_fraction <= 1.0))
    throw InvalidArgument("surface voxels: sample_fraction must be in (0, 1]");
  const double step = resolution * options.sample_fraction;
  const double inv = 1.0 / resolution;
  const std::vector<Face> faces = sceneFaces(scene, options);
  double samples = 0.0;
  for (const Face& f : faces)
    samples += (std::ceil(f.e1.norm() / step) + 1) * (std::ceil(f.e2.norm() / step) + 1);
  if (!(samples <= 2147483648.0))
    throw InvalidArgument("surface voxels: the scene needs too many samples at this resolution");

  const double nudge = kNudgeCells * resolution;
  std::vector<VoxelKey> keys;
  for (const Face& f : faces) {
    const double l1 = f.e1.norm(), l2 = f.e2.norm();
    const int n1 = static_cast<int>(std::ceil(l1 / step)) + 1;
    const int n2 = static_cast<int>(std::ceil(l2 / step)) + 1;
    // Keep samples a nudge inside the face's edges and on its seen side.
    const double e1 = l1 > 2 * nudge ? nudge / l1 : 0.5, e2 = l2 > 2 * nudge ? nudge / l2 : 0.5;
    const Eigen::Vector3d off = f.corner + nudge * f.seen;
    for (int b = 0; b < n2; ++b) {
      const double t = std::clamp(n2 > 1 ? double(b) / (n2 - 1) : 0.5, e2, 1.0 - e2);
      for (int a = 0; a < n1; ++a) {
        const double s = std::clamp(n1 > 1 ? double(a) / (n1 - 1) : 0.5, e1, 1.0 - e1);
        const Eigen::Vector3d p = off + s * f.e1 + t * f.e2;
        VoxelKey k;
        if (!cellIndexChecked(p.x(), inv, k.x) || !cellIndexChecked(p.y(), inv, k.y) ||
            !cellIndexChecked(p.z(), inv, k.z))
          continue;
        if (options.region && !options.region->contains(Eigen::Vector3d(
                                  cellCenterOf(k.x, resolution), cellCenterOf(k.y, resolution),
                                  cellCenterOf(k.z, resolution))))
          continue;
        // Consecutive samples mostly share a cell: skip the obvious repeats early.
        if (keys.empty() || keys.back() != k)
          keys.push_back(k);
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace pvgrid
