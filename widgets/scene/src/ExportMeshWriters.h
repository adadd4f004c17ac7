#pragma once
/// \file ExportMeshWriters.h
/// The writers behind writeMesh, one per format; they write to a stream (writeMesh makes the
/// file atomic). Internal to the scene library.

#include <ostream>

#include "pvgrid/scene/Export.h"

namespace pvgrid::detail {

/// Vertex colours of `mesh`: color_map(p) per vertex as 8-bit sRGB, 3 bytes per vertex.
std::vector<std::uint8_t> vertexColors(const SurfaceMesh& mesh, ColorMapName color_map);

/// Binary little-endian PLY: x y z (float), red green blue (uchar), p (float); faces as
/// `list uchar int vertex_indices`.
void writePly(const SurfaceMesh& mesh, const MeshExportOptions& options, std::ostream& out);
/// Binary STL: an 80-byte header, the triangle count, then normal, 3 vertices and a zero
/// attribute word per triangle (quads split in two).
void writeStl(const SurfaceMesh& mesh, std::ostream& out);
/// Wavefront OBJ text: `v x y z` lines, then `f a b c [d]` (1-based).
void writeObj(const SurfaceMesh& mesh, std::ostream& out);
/// glTF 2.0: JSON with an embedded base64 buffer (binary = false) or a GLB container.
void writeGltf(const SurfaceMesh& mesh, const MeshExportOptions& options, bool binary,
               std::ostream& out);

}  // namespace pvgrid::detail
