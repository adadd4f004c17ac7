#pragma once
/// \file InputMap.h
/// The map a command works on: a map file read as it is (.pvg, .bt, .ot), or a dataset (anything
/// loadDataset reads) integrated on the fly, every stop at its odometry pose. Shared by the
/// commands that need a voxel grid (export, render).

#include <optional>
#include <string>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/VoxelGrid.h"

namespace pvgrid::cli {

/// What a command's INPUT gave.
struct LoadedInput {
  /// The dataset, when INPUT was one (empty for map files).
  std::optional<Dataset> dataset;
  /// The voxel grid: read from the map file, or built from the dataset.
  std::optional<VoxelGrid> grid;
};

/// Integrates every stop of `dataset` at its odometry pose Dataset::odometryPose(k), in stop order,
/// into a grid with default options at `resolution` and `mode` (the dataset's sensor gives
/// sigma_range(r) in relaxed mode). Reports "integrating stop K/N" on `progress`.
VoxelGrid buildGridFromDataset(const Dataset& dataset, double resolution, OccupancyMode mode,
                               Progress& progress);

/// Loads `path`: a map file (resolution and mode are then not used) or a dataset, from which the
/// grid is built with buildGridFromDataset. With build_grid = false only the dataset is loaded
/// (grid stays empty) for dataset inputs; map files always give their grid.
LoadedInput loadInputMap(const std::string& path, double resolution, OccupancyMode mode,
                         Progress& progress, bool build_grid = true);

/// Parses "crisp" or "relaxed"; throws InvalidArgument naming the valid modes.
OccupancyMode parseOccupancyMode(const std::string& name);

}  // namespace pvgrid::cli
