#pragma once
/// \file DatasetManifest.h
/// The dataset manifest `dataset.json` (docs/formats.md): sensor, sweep files, per-stop odometry
/// command U_k and optional ground-truth pose, optional ground-truth scene.

#include <string>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"

namespace pvgrid {

/// Reads `dataset.json` (or the folder holding one) and every sweep file it names, reporting
/// progress per sweep file and throwing Cancelled when `progress` asks to stop.
Dataset readDatasetManifest(const std::string& path, Progress& progress = nullProgress());

/// Writes a dataset into `folder`: dataset.json, one sweep CSV per stop (`stop_NN.csv`), and,
/// when the dataset has one, the scene as `scene.json`. Stops must hold sweeps.
void writeDataset(const std::string& folder, const Dataset& dataset);

}  // namespace pvgrid
