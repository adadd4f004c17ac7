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
/// when the dataset has one, the scene as `scene.json`. Stops must hold sweeps. The files are
/// written as one set (AtomicFileSet): if any of them cannot be written, none of the folder's
/// files changes.
void writeDataset(const std::string& folder, const Dataset& dataset);

/// Throws FileError unless writeDataset could write a dataset of `stops` stops into `folder`:
/// the folder exists or can be created, and none of the files it would write is a folder.
/// Commands call it before the work that makes the dataset.
void checkDatasetWritable(const std::string& folder, std::size_t stops);

}  // namespace pvgrid
