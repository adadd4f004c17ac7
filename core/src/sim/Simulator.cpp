#include "pvgrid/sim/Simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

/// Index of the odometry stream among the streams of one seed (stop k's sweep uses k + 1).
constexpr std::uint64_t kOdometryStream = 0;

void validateScene(const Scene& scene) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok)
      throw InvalidArgument("cannot simulate the scene: " + what);
  };
  require(!scene.stops.empty(), "it has no stops");
  require(scene.sweep.lines >= 1, "sweep.lines must be at least 1");
  require(std::isfinite(scene.sweep.tilt_start) && std::isfinite(scene.sweep.tilt_end),
          "the sweep's tilt range must be finite");
  require(scene.noise.dropout >= 0.0 && scene.noise.dropout <= 1.0,
          "noise.dropout must be in [0, 1]");
  require(scene.noise.odometry_epsilon >= 0.0, "noise.odometry_epsilon must be >= 0");
  require(std::isfinite(scene.noise.range_sigma), "noise.range_sigma must be finite");
}

std::string stopName(std::size_t k) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "stop %02zu", k);
  return buffer;
}

}  // namespace

SensorModel sampleSensor() {
  SensorModel sensor = SensorModel::hokuyoUtm30lx();
  sensor.mount = Pose::fromXyzRpy(0.0, 0.0, 0.4, 0.0, 0.0, 0.0);
  sensor.optical_offset = Eigen::Vector3d(0.0, 0.0, 0.04);
  return sensor;
}

Pose noisyOdometry(const Pose& command, double epsilon, const SimulationOptions& options,
                   Random& random) {
  Vector6d v = command.toVector();
  for (int c = 0; c < 6; ++c) {
    const double floor =
        c < 3 ? options.odometry_floor_translation : options.odometry_floor_rotation;
    const double sigma = std::max(epsilon * std::abs(v[c]), floor);
    v[c] += sigma * random.normal();
  }
  return Pose::fromVector(v);
}

Dataset simulateDataset(const Scene& scene, const SimulationOptions& options, Progress& progress) {
  validateScene(scene);
  options.sensor.validate();

  Dataset dataset;
  dataset.kind = DatasetKind::Manifest;
  dataset.name = "simulated scene (seed " + std::to_string(options.seed) + ")";
  dataset.sensor = options.sensor;
  dataset.scene = scene;

  const SceneRayCaster caster(scene);
  Random odometry_random = Random::stream(options.seed, kOdometryStream);
  const std::size_t count = scene.stops.size();
  for (std::size_t k = 0; k < count; ++k) {
    throwIfCancelled(progress);
    progress.update(static_cast<double>(k) / count, "simulating sweeps");
    const Pose& truth = scene.stops[k];
    Stop stop;
    stop.name = stopName(k);
    Random sweep_random = Random::stream(options.seed, k + 1);
    stop.data =
        simulateSweep(caster, truth, scene.sweep, scene.noise, options.sensor, sweep_random);
    if (k == 0) {
      stop.odometry = truth;
    } else {
      stop.odometry = noisyOdometry(Pose::between(scene.stops[k - 1], truth),
                                    scene.noise.odometry_epsilon, options, odometry_random);
    }
    stop.truth = truth;
    dataset.stops.push_back(std::move(stop));
  }
  progress.update(1.0, "simulating sweeps");
  return dataset;
}

}  // namespace pvgrid
