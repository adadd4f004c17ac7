#include "pvgrid/pose/GaussianFusion.h"

#include <Eigen/Cholesky>

#include "pvgrid/Error.h"
#include "pvgrid/pose/PoseTangent.h"

namespace pvgrid {

Gaussian1d fuseGaussians(const Gaussian1d& first, const Gaussian1d& second) {
  const double s1 = first.variance;
  const double s2 = second.variance;
  if (!(s1 >= 0.0) || !(s2 >= 0.0) || s1 + s2 <= 0.0) {
    throw InvalidArgument("fuseGaussians: variances must be >= 0 and not both 0");
  }
  Gaussian1d fused;
  fused.mean = (s2 * first.mean + s1 * second.mean) / (s1 + s2);
  fused.variance = s1 * s2 / (s1 + s2);
  return fused;
}

PoseFusion fusePoses(const PoseWithCovariance& prior, const PoseWithCovariance& measurement) {
  const Pose difference = Pose::between(prior.mean, measurement.mean);
  const Matrix6d h = differenceJacobian(difference);
  const Matrix6d r = symmetrized(h * measurement.covariance * h.transpose());
  const Matrix6d& sigma = prior.covariance;
  const Matrix6d s = symmetrized(sigma + r);
  const Eigen::LLT<Matrix6d> llt(s);
  if (llt.info() != Eigen::Success || !s.allFinite()) {
    throw InvalidArgument("fusePoses: prior plus measurement covariance is not positive definite");
  }
  PoseFusion fusion;
  fusion.innovation = localDifference(prior.mean, measurement.mean);
  // K = Sigma S^-1, S and Sigma symmetric: K^T = S^-1 Sigma.
  fusion.gain = llt.solve(sigma).transpose();
  fusion.mahalanobis_squared = fusion.innovation.dot(llt.solve(fusion.innovation));
  const Matrix6d i_minus_k = Matrix6d::Identity() - fusion.gain;
  fusion.posterior.mean = retract(prior.mean, fusion.gain * fusion.innovation);
  fusion.posterior.covariance = symmetrized(i_minus_k * sigma * i_minus_k.transpose() +
                                            fusion.gain * r * fusion.gain.transpose());
  return fusion;
}

}  // namespace pvgrid
