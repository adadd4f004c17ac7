#pragma once
/// \file ExportFiles.h
/// One call per exported file, shared by `pvgrid export` and the workbench's File > Export: each
/// builds what it writes (mesh, dense volume, cell list...), refuses an empty result with a
/// message naming the file, writes the file atomically (Export.h) and returns the one-line
/// summary `pvgrid export` prints ("wrote FILE (...)").

#include <optional>
#include <string>
#include <vector>

#include "pvgrid/Progress.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/sweep/Cloud.h"

namespace pvgrid {

/// The size of the file at `path` for messages: "1.2 MB", "345 kB", "512 B" ("? B" when absent).
std::string fileSizeText(const std::string& path);

/// The smallest and largest p of the observed cells ("[0.12, 0.97]"), for messages; "none (no
/// observed cell)" for an empty grid.
std::string observedRangeText(const VoxelGrid& grid);

/// What a mesh export draws.
struct MeshRequest {
  /// The cells whose exposed faces form the mesh (when `iso` is not set).
  ProbabilityRange range;
  /// The iso-surface p = iso of the dense probability field instead of cell faces.
  std::optional<double> iso;
  /// Cell faces only of cells whose centre lies at or below this height (a hidden ceiling).
  std::optional<double> max_z;
};

/// A mesh ready to write and how it was made (for the summary line).
struct BuiltMesh {
  /// The mesh.
  SurfaceMesh mesh;
  /// "cell faces of p in (0.5, 1], 1234 quads" or "iso-surface p = 0.6, 567 triangles".
  std::string what;
};

/// Builds the mesh of `request` for the file `path` (named in errors). Throws InvalidArgument
/// when the mesh is empty, naming the map's observed range of p.
BuiltMesh buildExportMesh(const VoxelGrid& grid, const MeshRequest& request,
                          const std::string& path, Progress& progress = nullProgress());

/// Writes `built` to `path` in the format of its extension; returns the summary line.
std::string writeExportMesh(const BuiltMesh& built, const std::string& path,
                            const MeshExportOptions& options = {},
                            Progress& progress = nullProgress());

/// Writes the dense observed volume of `grid` (exportObservedVolume) as .vti; returns the
/// summary line.
std::string exportVolumeFile(const VoxelGrid& grid, const std::string& path,
                             Progress& progress = nullProgress());

/// Writes the hits of `cloud` (.pcd, .ply, .xyz by extension); `origin` says where they come
/// from in the summary line ("8 stops, world frame"). Throws InvalidArgument when the cloud has
/// no hit.
/// With `max_z`, only the hits at or below that height (a hidden ceiling).
std::string exportCloudFile(const Cloud& cloud, const std::string& path, const std::string& origin,
                            Progress& progress = nullProgress(),
                            std::optional<double> max_z = std::nullopt);

/// Writes `grid` as a map file by extension: .pvg (everything), .bt (occupied / free) or .ot
/// (log-odds). Throws InvalidArgument for another extension; returns the summary line.
std::string exportMapFile(const VoxelGrid& grid, const std::string& path,
                          Progress& progress = nullProgress());

/// The cells of a cell list for the file `path`: selectCells(grid, range, max_z). Throws
/// InvalidArgument when none is selected.
std::vector<VoxelKey> selectExportCells(const VoxelGrid& grid, const ProbabilityRange& range,
                                        const std::string& path,
                                        Progress& progress = nullProgress(),
                                        std::optional<double> max_z = std::nullopt);

/// Writes `cells` (selected by `range`) as CSV (writeCellsCsv); returns the summary line.
std::string exportCellsFile(const VoxelGrid& grid, const std::vector<VoxelKey>& cells,
                            const ProbabilityRange& range, const std::string& path,
                            Progress& progress = nullProgress());

}  // namespace pvgrid
