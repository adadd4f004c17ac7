#pragma once
/// \file Export.h
/// Exports of a voxel grid for other programs, without any VTK type: surface meshes (cell faces
/// or an iso-surface of the probability) as PLY, STL, OBJ or glTF 2.0; the dense probability
/// volume as a VTK image (.vti, for ParaView); the selected cells as CSV. Every file is written
/// atomically (temporary file beside the target, then rename). Formats: docs/formats.md,
/// "Exports".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/scene/MapLayers.h"

namespace pvgrid {

/// Parses an export's `--threshold`: "occupied" (the default range (0.5, 1]) or "P_MIN:P_MAX"
/// (the closed range, two numbers with 0 <= P_MIN <= P_MAX <= 1). Throws InvalidArgument naming
/// `option` otherwise.
ProbabilityRange parseCellThreshold(const std::string& text,
                                    const std::string& option = "--threshold");

/// "p in (0.5, 1]" or "p in [0.2, 0.8]", for messages.
std::string describeRange(const ProbabilityRange& range);

/// The observed cells of `grid` with p in `range` (never-observed cells are never taken), sorted
/// by key (z, then y, then x: x fastest), so that every export lists them in the same order.
/// With `max_z`, only cells whose centre lies at or below that height (the views' hidden
/// ceiling).
std::vector<VoxelKey> selectCells(const VoxelGrid& grid, const ProbabilityRange& range,
                                  std::optional<double> max_z = std::nullopt);

/// True when selectCells would take at least one cell (without collecting and sorting them).
bool anyCellSelected(const VoxelGrid& grid, const ProbabilityRange& range,
                     std::optional<double> max_z = std::nullopt);

/// A polygon mesh with the occupancy probability at every vertex. All faces have face_size
/// vertices (3: triangles, 4: quads), wound counter-clockwise seen from outside.
struct SurfaceMesh {
  /// Vertex positions, metres, world frame.
  std::vector<Eigen::Vector3f> vertices;
  /// Probability per vertex (cell faces: the cell's p; iso-surfaces: the iso level).
  std::vector<float> probability;
  /// face_size vertex indices per face.
  std::vector<std::uint32_t> indices;
  /// Vertices per face, 3 or 4.
  int face_size = 3;

  /// Number of faces.
  std::size_t faceCount() const { return face_size > 0 ? indices.size() / face_size : 0; }
  /// Number of triangles once quads are split in two.
  std::size_t triangleCount() const {
    return faceCount() * static_cast<std::size_t>(face_size - 2);
  }
  /// True when there is no face.
  bool empty() const { return indices.empty(); }
};

/// The exposed faces of the observed cells with p in `range` (a face is exposed when the cell
/// across it is not selected) as quads, wound outward; every vertex carries its cell's p
/// (vertices are shared between faces of equal p only). Two face-adjacent cells give 10 quads.
/// Empty when no cell is selected. With `max_z`, the cells whose centre lies at or below it.
SurfaceMesh buildCellFaceMesh(const VoxelGrid& grid, const ProbabilityRange& range,
                              std::optional<double> max_z = std::nullopt);

/// The iso-surface p = level (0 < level < 1) of `volume` (vtkFlyingEdges3D, unknown cells at the
/// prior 0.5) as triangles, p = level at every vertex. Throws InvalidArgument for a level
/// outside (0, 1); empty when the level is never crossed.
SurfaceMesh buildIsoSurfaceMesh(const DenseVolume& volume, double level);

/// The iso-surface of the whole grid: exportObservedVolume padded by one unknown cell (p = 0.5)
/// on every side, so that surfaces of levels above 0.5 are closed.
SurfaceMesh buildIsoSurfaceMesh(const VoxelGrid& grid, double level);

/// Mesh file formats, chosen by the file name's extension.
enum class MeshFormat {
  Ply,   ///< .ply: binary little-endian, vertex colours + float property "p", quads kept.
  Stl,   ///< .stl: binary, triangles with facet normals, no colours.
  Obj,   ///< .obj: text, quads kept, no colours.
  Gltf,  ///< .gltf: glTF 2.0 JSON with the buffer embedded as a base64 data URI; COLOR_0.
  Glb,   ///< .glb: binary glTF 2.0 (JSON + BIN chunks); COLOR_0.
};

/// The format of `path` by extension (case-insensitive); throws InvalidArgument naming the
/// known extensions.
MeshFormat meshFormatOfPath(const std::string& path);
/// "PLY", "STL", "OBJ", "glTF", "GLB".
const char* meshFormatName(MeshFormat format);
/// True when the format stores vertex colours (PLY, glTF, GLB).
bool meshFormatHasColors(MeshFormat format);

/// Options of writeMesh.
struct MeshExportOptions {
  /// Vertex colour = color_map(p) over p in [0, 1] (absolute, comparable between files).
  ColorMapName color_map = ColorMapName::Viridis;
};

/// Writes `mesh` in the format of `path`'s extension, atomically. Throws InvalidArgument for an
/// unknown extension or an empty mesh, FileError when writing fails.
void writeMesh(const SurfaceMesh& mesh, const std::string& path,
               const MeshExportOptions& options = {});

/// Writes `volume` as a VTK XML image (.vti, binary appended, zlib-compressed): origin = the
/// first cell's centre, spacing = the resolution, point data "p" (float32, the prior 0.5 at
/// unknown cells; the active scalars) and "unknown" (uint8, 1 = never observed).
/// Throws InvalidArgument for an empty volume, FileError when writing fails.
void writeVolumeVti(const DenseVolume& volume, const std::string& path);

/// Writes `cells` of `grid` as CSV: header `x,y,z,p`, then one row per cell in the given order,
/// the cell centre in metres and p, each with 6 decimals ('.' separator, any locale).
void writeCellsCsv(const VoxelGrid& grid, const std::vector<VoxelKey>& cells,
                   const std::string& path);

}  // namespace pvgrid
