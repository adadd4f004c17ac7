/// \file main.cpp
/// Builds a voxel grid through the installed package and prints two cells' probabilities.
/// Two sweeps of three beams from the centre of cell (0, 0, 0): the end-point cell two metres
/// along x was hit twice, the cell halfway was crossed twice.

#include <cstdio>
#include <exception>

#include <pvgrid/Version.h>
#include <pvgrid/map/VoxelGrid.h>
#include <pvgrid/sweep/Cloud.h>

int main() {
  try {
    pvgrid::OccupancyOptions options;
    options.resolution = 0.1;
    options.threads = 1;
    pvgrid::VoxelGrid grid(options);

    const Eigen::Vector3f origin(0.05f, 0.05f, 0.05f);
    pvgrid::Cloud cloud;
    cloud.add(Eigen::Vector3f(2.05f, 0.05f, 0.05f), origin, pvgrid::BeamKind::Hit);
    cloud.add(Eigen::Vector3f(0.05f, 2.05f, 0.05f), origin, pvgrid::BeamKind::Hit);
    cloud.add(Eigen::Vector3f(0.05f, 0.05f, 2.05f), origin, pvgrid::BeamKind::Hit);
    grid.integrate(cloud, 0);
    grid.integrate(cloud, 1);

    const double hit = grid.probability(Eigen::Vector3d(2.05, 0.05, 0.05));
    const double crossed = grid.probability(Eigen::Vector3d(1.05, 0.05, 0.05));
    std::printf("pvgrid %s: hit %.6f crossed %.6f\n", pvgrid::version(), hit, crossed);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pvgrid_consumer: %s\n", e.what());
    return 1;
  }
}
