#pragma once
/// \file PathPreview.h
/// A path preview (method.md, "The vector field"): gradient descent from a start to a goal on the
/// potential U(x) = w_obstacle * p(x) + w_goal * |x - goal|, where p is the trilinearly
/// interpolated probability field. Not a planner: it reports honestly when it gets stuck.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/Gradient.h"

namespace pvgrid {

struct DenseVolume;

/// Options of previewPath.
struct PathPreviewOptions {
  /// Weight of the probability term (p is dimensionless).
  double w_obstacle = 1.0;
  /// Weight of the goal attraction, per metre of distance to the goal.
  double w_goal = 1.0;
  /// Nominal step length in cells (> 0); a step is never longer than the distance to the goal.
  double step_cells = 0.5;
  /// The goal is reached within this many cells of it (> 0).
  double goal_tolerance_cells = 1.0;
  /// Most accepted steps (>= 1).
  int max_steps = 20000;
  /// A cell with p above this is occupied and never entered.
  double occupied_threshold = 0.5;
  /// AsPrior: unknown cells are p = 0.5 and may be crossed. Masked: unknown cells are not entered.
  UnknownHandling unknown = UnknownHandling::AsPrior;
  /// A rejected step is halved at most this many times before the descent gives up.
  int max_halvings = 6;
};

/// Why a preview ended.
enum class PathStop : unsigned char {
  Reached,       ///< Within goal_tolerance of the goal.
  LocalMinimum,  ///< No step along -grad U lowers U: a local minimum of the potential.
  Blocked,       ///< Every step along -grad U would enter an occupied (or, Masked, unknown) cell.
  LeftVolume,    ///< Every step along -grad U would leave the volume.
  MaxSteps,      ///< options.max_steps taken.
  InvalidStart,  ///< The start is outside the volume or in an occupied / masked cell.
};

/// The previewed path.
struct PathPreview {
  /// Start first, then each accepted step; never inside an occupied cell.
  std::vector<Eigen::Vector3d> points;
  /// True only when stop == Reached.
  bool reached = false;
  /// Why it ended.
  PathStop stop = PathStop::MaxSteps;
  /// A sentence saying why, with the position where it ended.
  std::string reason;
  /// Polyline length, metres.
  double length = 0.0;
  /// Distance from the last point to the goal, metres.
  double goal_distance = 0.0;
  /// U = w_obstacle * p + w_goal * |x - goal| at the last point (trilinear p).
  double potential = 0.0;
};

/// Descends U from `start`: each step goes a fixed length s along d = -grad U / |grad U| with
/// grad U = w_obstacle * grad p (the trilinearly interpolated central-difference field) +
/// w_goal * (x - goal) / |x - goal|. A step x -> c is accepted when c lies in the volume, is not
/// in an occupied cell and lowers U, the change being measured along the step with the field
/// itself (trapezoid rule: dU = s/2 * (d . grad U(x) + d . grad U(c)) < 0), so that the
/// potential descended is the one whose gradient the field is. A rejected step is halved up to
/// max_halvings times, then the descent stops with LocalMinimum, Blocked or LeftVolume.
/// PathPreview::potential reports U with the trilinear p. Throws InvalidArgument for options
/// out of range.
PathPreview previewPath(const DenseVolume& volume, const GradientField& gradient,
                        const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                        const PathPreviewOptions& options = {});
/// As above, computing the gradient of `volume` with options.unknown first.
PathPreview previewPath(const DenseVolume& volume, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, const PathPreviewOptions& options = {});

}  // namespace pvgrid
