#pragma once
/// \file DatasetReader.h
/// Opens any supported input as a Dataset: a dataset folder or manifest, a 3DTK scan folder, a
/// native sweep CSV, or a single point cloud (PCD, PLY, XYZ/CSV text).

#include <string>

#include "pvgrid/Progress.h"
#include "pvgrid/dataset/Dataset.h"

namespace pvgrid {

/// Decides what kind of input `path` is, from the file system and the first bytes of the file.
/// Throws FileError when the path does not exist, ParseError when it is no supported input.
DatasetKind detectInputKind(const std::string& path);

/// Loads `path` completely or throws (FileError, ParseError): never a half-loaded dataset.
Dataset loadDataset(const std::string& path, Progress& progress = nullProgress());

}  // namespace pvgrid
