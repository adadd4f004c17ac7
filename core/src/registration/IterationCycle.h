#pragma once
/// \file IterationCycle.h
/// Tells when an ICP iteration cycles: nearest-neighbour correspondences can flip between two
/// (or a few) sets, each step undoing the one before, so the iteration comes back to a
/// transform it had a few iterations ago and would step the same cycle until its limit. Such an
/// iteration is as converged as it gets. Private to the registration code.

#include <cmath>

#include <Eigen/Geometry>

namespace pvgrid::detail {

/// The transforms of the last iterations of one alignment.
class IterationCycle {
 public:
  /// Longest cycle looked for, in iterations.
  static constexpr int kMaxLength = 4;

  /// `guess` is the transform before the first iteration. Two transforms are the same when they
  /// differ by less than `epsilon_m` and `epsilon_rad`; a cycle counts only when every
  /// transform in it lies within `spread_m` and `spread_rad` of the current one (a cycle of
  /// poses centimetres apart is no convergence).
  IterationCycle(const Eigen::Matrix4d& guess, double epsilon_m, double epsilon_rad,
                 double spread_m, double spread_rad)
      : epsilon_m_(epsilon_m),
        epsilon_rad_(epsilon_rad),
        spread_m_(spread_m),
        spread_rad_(spread_rad) {
    recent_[0] = guess;
  }

  /// Records the transform after the next iteration; true when the iteration has come back to
  /// the transform of 2..kMaxLength iterations before, within the spread all along.
  bool add(const Eigen::Matrix4d& transform) {
    ++count_;
    bool cycle = false;
    for (int lag = 2; lag <= kMaxLength && lag <= count_ && !cycle; ++lag) {
      if (!within(transform, at(count_ - lag), epsilon_m_, epsilon_rad_))
        continue;
      cycle = true;
      for (int between = 1; between < lag; ++between)
        cycle = cycle && within(transform, at(count_ - between), spread_m_, spread_rad_);
    }
    recent_[count_ % (kMaxLength + 1)] = transform;
    return cycle;
  }

 private:
  /// The transform after iteration i (0: the guess), for the last kMaxLength iterations.
  const Eigen::Matrix4d& at(int i) const { return recent_[i % (kMaxLength + 1)]; }

  static bool within(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double metres,
                     double radians) {
    const Eigen::Matrix3d turn = a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose();
    return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm() < metres &&
           Eigen::AngleAxisd(turn).angle() < radians;
  }

  double epsilon_m_;
  double epsilon_rad_;
  double spread_m_;
  double spread_rad_;
  /// Iterations recorded.
  int count_ = 0;
  /// The transforms after iterations count_ - kMaxLength .. count_.
  Eigen::Matrix4d recent_[kMaxLength + 1];
};

}  // namespace pvgrid::detail
