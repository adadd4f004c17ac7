#pragma once
/// \file Simulator.h
/// The virtual tilting laser: ray-casts a Scene from each predetermined stop and produces a
/// Dataset (raw sweeps with per-beam timing, noisy odometry U_k, ground-truth poses and scene).

#include <cstdint>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/sim/Random.h"
#include "pvgrid/sim/Scene.h"
#include "pvgrid/sim/SceneRayCaster.h"
#include "pvgrid/sweep/SensorModel.h"
#include "pvgrid/sweep/Sweep.h"

namespace pvgrid {

/// The sensor of simulated data: a Hokuyo UTM-30LX whose tilt axis sits 0.4 m above the robot
/// origin (T_mount = (0, 0, 0.4)), with the optical centre 4 cm off the axis (o = (0, 0, 0.04)).
SensorModel sampleSensor();

/// How a scene is simulated.
struct SimulationOptions {
  /// Seed of all random numbers (range noise, dropout, odometry noise).
  std::uint64_t seed = 1;
  /// The virtual sensor.
  SensorModel sensor = sampleSensor();
  /// Smallest one-sigma odometry noise of x, y, z, metres.
  double odometry_floor_translation = 1e-4;
  /// Smallest one-sigma odometry noise of roll, pitch, yaw, radians.
  double odometry_floor_rotation = 1e-4;
};

/// The timing of one planned sweep without ranges: line i starts at t'_initial(i) = i *
/// line_period, t_initial = 0, t_final = the time of the last line's last beam, phi goes from
/// tilt_start to tilt_end, and no line records its tilt (phi is interpolated per beam).
Sweep plannedSweep(const SweepPlan& plan, const SensorModel& sensor);

/// One sweep from a robot standing still at `robot` (world frame): each beam is cast along the
/// exact geometry sweepToCloud uses, then gets Gaussian range noise, dropout, and is rounded to
/// millimetres. No hit within range_max gives 0 (no return).
Sweep simulateSweep(const SceneRayCaster& caster, const Pose& robot, const SweepPlan& plan,
                    const SceneNoise& noise, const SensorModel& sensor, Random& random);

/// A noisy reading of the odometry command `command`: each of (x, y, z, roll, pitch, yaw) gets
/// Gaussian noise with sigma_c = max(epsilon * |c|, floor).
Pose noisyOdometry(const Pose& command, double epsilon, const SimulationOptions& options,
                   Random& random);

/// Simulates every stop of `scene`: sweep k from the true pose T_k, U_k = between(T_{k-1}, T_k)
/// plus odometry noise (U_0 = T_0 exactly), truth = T_k, dataset.scene = scene. The same scene
/// and seed always give the same dataset. Throws InvalidArgument for an unusable scene or
/// sensor, Cancelled when `progress` asks to stop.
Dataset simulateDataset(const Scene& scene, const SimulationOptions& options,
                        Progress& progress = nullProgress());

}  // namespace pvgrid
