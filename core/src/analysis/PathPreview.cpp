#include "pvgrid/analysis/PathPreview.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"

namespace pvgrid {
namespace {

std::string at(const Eigen::Vector3d& x) {
  std::ostringstream s;
  s << "(" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return s.str();
}

void validate(const PathPreviewOptions& o) {
  if (!(o.w_obstacle >= 0.0) || !(o.w_goal >= 0.0) || !(o.step_cells > 0.0) ||
      !(o.goal_tolerance_cells > 0.0) || o.max_steps < 1 || !(o.occupied_threshold > 0.0) ||
      !(o.occupied_threshold < 1.0) || o.max_halvings < 0 || o.max_halvings > 30)
    throw InvalidArgument(
        "path preview: weights must be >= 0, step_cells and goal_tolerance_cells > 0, max_steps "
        ">= 1, occupied_threshold in (0, 1), max_halvings 0 to 30");
}

/// What a candidate position is.
enum class Place { Free, Outside, Occupied };

class Descent {
 public:
  Descent(const DenseVolume& volume, const GradientField& gradient, const Eigen::Vector3d& goal,
          const PathPreviewOptions& options)
      : volume_(volume), gradient_(gradient), goal_(goal), options_(options) {}

  Place place(const Eigen::Vector3d& x) const {
    const Lattice& l = volume_.lattice;
    if (!l.containsPoint(x))
      return Place::Outside;
    const Eigen::Vector3i c = l.nearestCell(x);
    const std::size_t n = l.index(c.x(), c.y(), c.z());
    if (volume_.unknown[n])
      return options_.unknown == UnknownHandling::Masked ? Place::Occupied : Place::Free;
    return volume_.probability[n] > options_.occupied_threshold ? Place::Occupied : Place::Free;
  }

  double potential(const Eigen::Vector3d& x) const {
    return options_.w_obstacle * sampleTrilinear(volume_, x).probability +
           options_.w_goal * (x - goal_).norm();
  }

  Eigen::Vector3d gradient(const Eigen::Vector3d& x) const {
    Eigen::Vector3d g = options_.w_obstacle * sampleGradient(gradient_, x).gradient;
    const Eigen::Vector3d to_x = x - goal_;
    const double r = to_x.norm();
    if (r > 0.0)
      g += options_.w_goal * to_x / r;
    return g;
  }

 private:
  const DenseVolume& volume_;
  const GradientField& gradient_;
  Eigen::Vector3d goal_;
  const PathPreviewOptions& options_;
};

void finish(PathPreview& path, PathStop stop, const std::string& why, const Eigen::Vector3d& goal,
            double potential) {
  path.stop = stop;
  path.reached = stop == PathStop::Reached;
  path.reason = why + " at " + at(path.points.back());
  path.goal_distance = (path.points.back() - goal).norm();
  path.potential = potential;
}

}  // namespace

PathPreview previewPath(const DenseVolume& volume, const GradientField& gradient,
                        const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                        const PathPreviewOptions& options) {
  validate(options);
  if (gradient.lattice.dims != volume.lattice.dims)
    throw InvalidArgument("path preview: gradient and volume lattices differ");
  const Descent descent(volume, gradient, goal, options);
  PathPreview path;
  path.points.push_back(start);
  if (descent.place(start) != Place::Free) {
    finish(path, PathStop::InvalidStart, "start is outside the volume or in a blocked cell", goal,
           0.0);
    return path;
  }
  const double h = volume.lattice.spacing;
  const double step = options.step_cells * h;
  const double tolerance = options.goal_tolerance_cells * h;
  Eigen::Vector3d x = start;
  for (int n = 0; n < options.max_steps; ++n) {
    const double to_goal = (x - goal).norm();
    if (to_goal <= tolerance) {
      finish(path, PathStop::Reached, "goal reached", goal, descent.potential(x));
      return path;
    }
    const Eigen::Vector3d g = descent.gradient(x);
    const double gn = g.norm();
    if (!(gn > 1e-12)) {
      finish(path, PathStop::LocalMinimum, "grad U vanishes: local minimum", goal,
             descent.potential(x));
      return path;
    }
    const Eigen::Vector3d d = -g / gn;
    double s = std::min(step, to_goal);
    bool accepted = false;
    bool saw_occupied = false;
    bool saw_outside = false;
    for (int k = 0; k <= options.max_halvings && !accepted; ++k, s *= 0.5) {
      const Eigen::Vector3d c = x + s * d;
      const Place p = descent.place(c);
      if (p == Place::Occupied) {
        saw_occupied = true;
        continue;
      }
      if (p == Place::Outside) {
        saw_outside = true;
        continue;
      }
      // Change of U along the step by the trapezoid rule on grad U: the potential whose
      // gradient is the interpolated field (the pointwise trilinear p and the central
      // differences disagree within a cell, so comparing U values directly would stall).
      const double du = 0.5 * s * (d.dot(g) + d.dot(descent.gradient(c)));
      if (du < 0.0) {
        path.length += (c - x).norm();
        path.points.push_back(c);
        x = c;
        accepted = true;
      }
    }
    if (!accepted) {
      const double u = descent.potential(x);
      if (saw_occupied)
        finish(path, PathStop::Blocked, "descent would enter an occupied cell", goal, u);
      else if (saw_outside)
        finish(path, PathStop::LeftVolume, "descent would leave the volume", goal, u);
      else
        finish(path, PathStop::LocalMinimum, "no step lowers U: local minimum", goal, u);
      return path;
    }
  }
  const double u = descent.potential(x);
  if ((x - goal).norm() <= tolerance)
    finish(path, PathStop::Reached, "goal reached", goal, u);
  else
    finish(path, PathStop::MaxSteps, "max_steps taken", goal, u);
  return path;
}

PathPreview previewPath(const DenseVolume& volume, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, const PathPreviewOptions& options) {
  GradientOptions g;
  g.unknown = options.unknown;
  return previewPath(volume, computeGradient(volume, g), start, goal, options);
}

}  // namespace pvgrid
