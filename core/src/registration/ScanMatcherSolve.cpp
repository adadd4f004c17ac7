// The matcher's own Gauss-Newton iterations (MatchSolver::GaussNewton): GICP, point-to-plane and
// point-to-point costs, one linearised least-squares step per iteration (PCL's GICP runs a BFGS
// of up to 20 inner iterations per correspondence set instead), parallel over the source points.

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "../map/Parallel.h"
#include "IterationCycle.h"
#include "ScanMatcherDetail.h"

namespace pvgrid::detail {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// Successive steps this aligned (cosine) count as one creeping series.
constexpr double kExtrapolationCosine = 0.9;
/// The extrapolated rest of a series is at most this many steps.
constexpr double kMaxExtrapolation = 4.0;
/// A cycle of transforms counts as convergence when it spans at most this share of the
/// stage's leaf (1 mm without downsampling) and kCycleSpreadRadians.
constexpr double kCycleSpreadShareOfLeaf = 0.01;
constexpr double kCycleSpreadRadians = 1e-3;

/// The normal equations of one iteration (H delta = -g), summed over correspondences.
struct Normal {
  Matrix6 h = Matrix6::Zero();
  Vector6 g = Vector6::Zero();
  std::size_t count = 0;

  void add(const Normal& o) {
    h += o.h;
    g += o.g;
    count += o.count;
  }
};

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Nearest target point of every moved source point within the correspondence distance (-1
/// where none).
void correspondences(const PreparedCloud& source, const PreparedCloud& target,
                     const Eigen::Matrix4d& transform, float max_squared, int threads,
                     std::vector<int>& nearest) {
  nearest.assign(source.size(), -1);
  const Eigen::Matrix3f r = transform.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = transform.topRightCorner<3, 1>().cast<float>();
  runParallel(threads, [&](int th) {
    std::size_t begin = 0, end = 0;
    shareOf(source.size(), threads, th, begin, end);
    float d = 0.0f;
    for (std::size_t i = begin; i < end; ++i)
      nearest[i] = target.tree().tree().nearest(r * source.points()[i] + t, max_squared, d);
  });
}

/// Accumulates the normal equations of the method at `transform` (left perturbation
/// delta = (v, w): T <- exp(delta) T, so d(moved)/d delta = [I, -[moved]x]).
Normal normalEquations(const PreparedCloud& source, const PreparedCloud& target,
                       const Eigen::Matrix4d& transform, const std::vector<int>& nearest,
                       MatchMethod method, int threads) {
  const Eigen::Matrix3d r = transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d t = transform.topRightCorner<3, 1>();
  std::vector<Normal> parts(static_cast<std::size_t>(threads));
  runParallel(threads, [&](int th) {
    std::size_t begin = 0, end = 0;
    shareOf(source.size(), threads, th, begin, end);
    Normal& n = parts[static_cast<std::size_t>(th)];
    for (std::size_t i = begin; i < end; ++i) {
      const int j = nearest[i];
      if (j < 0)
        continue;
      const Eigen::Vector3d q = r * source.points()[i].cast<double>() + t;
      const Eigen::Vector3d b = target.points()[static_cast<std::size_t>(j)].cast<double>();
      const Eigen::Vector3d e = q - b;
      switch (method) {
        case MatchMethod::Gicp: {
          const Eigen::Matrix3d c = target.covariance(static_cast<std::size_t>(j)) +
                                    r * source.covariance(i) * r.transpose();
          const Eigen::Matrix3d m = c.inverse();
          Eigen::Matrix<double, 3, 6> jac;
          jac.leftCols<3>().setIdentity();
          jac.rightCols<3>() = -skew(q);
          const Eigen::Matrix<double, 6, 3> jtm = jac.transpose() * m;
          n.h.noalias() += jtm * jac;
          n.g.noalias() += jtm * e;
          break;
        }
        case MatchMethod::PointToPlane: {
          const Eigen::Vector3d normal =
              target.normals()[static_cast<std::size_t>(j)].cast<double>();
          if (normal.isZero())
            continue;
          Vector6 row;
          row.head<3>() = normal;
          row.tail<3>() = q.cross(normal);
          n.h.noalias() += row * row.transpose();
          n.g.noalias() += row * normal.dot(e);
          break;
        }
        case MatchMethod::PointToPoint: {
          Eigen::Matrix<double, 3, 6> jac;
          jac.leftCols<3>().setIdentity();
          jac.rightCols<3>() = -skew(q);
          n.h.noalias() += jac.transpose() * jac;
          n.g.noalias() += jac.transpose() * e;
          break;
        }
      }
      ++n.count;
    }
  });
  Normal total;
  for (const Normal& p : parts)
    total.add(p);
  return total;
}

/// The transform exp(delta) of a step delta = (v, w) (rotation vector w, translation v).
Eigen::Matrix4d stepOf(const Vector6& delta) {
  Eigen::Matrix4d step = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d w = delta.tail<3>();
  const double angle = w.norm();
  if (angle > 0.0)
    step.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  step.topRightCorner<3, 1>() = delta.head<3>();
  return step;
}

}  // namespace

Alignment solveAlignment(PreparedCloud& source, PreparedCloud& target, const Eigen::Matrix4d& guess,
                         const ScanMatcherOptions& options) {
  const int threads = matchThreads(options, source.size());
  const float max_squared =
      static_cast<float>(options.max_correspondence_distance * options.max_correspondence_distance);
  if (options.method == MatchMethod::Gicp)
    source.ensureAllPlanes(matchThreads(options, source.size()));

  Alignment out;
  Eigen::Matrix4d transform = guess;
  std::vector<int> nearest;
  Vector6 previous = Vector6::Zero();
  // A cycle between correspondence sets (the 3DTK scans' stop 1: two transforms 33 um apart,
  // until the iteration limit) ends the iteration as converged.
  const double spread_m =
      options.voxel_leaf_size > 0.0 ? kCycleSpreadShareOfLeaf * options.voxel_leaf_size : 1e-3;
  IterationCycle cycle(guess, options.transformation_epsilon, options.rotation_epsilon, spread_m,
                       kCycleSpreadRadians);
  while (out.iterations < options.max_iterations) {
    correspondences(source, target, transform, max_squared, threads, nearest);
    if (options.method != MatchMethod::PointToPoint)
      target.ensurePlanes(nearest, threads);
    const Normal n = normalEquations(source, target, transform, nearest, options.method, threads);
    if (n.count < 6)
      break;  // nothing to align to: not converged
    const Vector6 delta = n.h.ldlt().solve(-n.g);
    if (!delta.allFinite())
      break;
    const Eigen::Vector3d v = delta.head<3>();
    const double angle = delta.tail<3>().norm();
    transform = stepOf(delta) * transform;
    ++out.iterations;
    if (options.keep_iterations)
      out.iteration_transforms.push_back(transform);
    if (v.norm() < options.transformation_epsilon && angle < options.rotation_epsilon) {
      out.converged = true;
      break;
    }
    // ICP creeps along weakly constrained directions: successive steps keep their direction
    // and shrink by a constant ratio. Then the rest of the geometric series is taken at once
    // (at most kMaxExtrapolation steps); the next iteration's correspondences correct it.
    if (previous.allFinite() && !previous.isZero()) {
      const double cosine = delta.dot(previous) / (delta.norm() * previous.norm());
      const double ratio = delta.norm() / previous.norm();
      if (cosine > kExtrapolationCosine && ratio < 1.0) {
        const Vector6 extra = std::min(ratio / (1.0 - ratio), kMaxExtrapolation) * delta;
        transform = stepOf(extra) * transform;
        previous = Vector6::Zero();  // the next step starts a new series
      } else {
        previous = delta;
      }
    } else {
      previous = delta;
    }
    if (cycle.add(transform)) {
      out.converged = true;
      break;
    }
  }
  out.transform = transform;
  out.converged = out.converged && transform.allFinite();
  return out;
}

}  // namespace pvgrid::detail
