#pragma once
/// \file ExportReadBack.h
/// Reading exported files back in tests (header only): raw bytes, little-endian numbers, base64,
/// text lines, the exposed faces of a cell selection counted straight from the grid, and the
/// polygons of a mesh file through VTK's readers. Shared by the scene's, the command line's and
/// the workbench's export tests.

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <vtkCompositeDataIterator.h>
#include <vtkGLTFReader.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/MapLayers.h"

namespace pvgrid::test {

/// The whole file at `path` (empty when it cannot be read).
inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The little-endian uint32 at `offset` of `bytes`.
inline std::uint32_t u32At(const std::string& bytes, std::size_t offset) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<std::uint8_t>(bytes[offset + i]);
  return v;
}

/// The little-endian float32 at `offset` of `bytes`.
inline float f32At(const std::string& bytes, std::size_t offset) {
  const std::uint32_t v = u32At(bytes, offset);
  float f = 0.0f;
  std::memcpy(&f, &v, sizeof f);
  return f;
}

/// Decodes standard base64 (stops at the first '=').
inline std::string base64Decode(const std::string& text) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=')
      break;
    acc = (acc << 6) | static_cast<std::uint32_t>(kAlphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<char>((acc >> bits) & 0xFF));
    }
  }
  return bytes;
}

/// The lines of `text` without their '\n'.
inline std::vector<std::string> textLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

/// Exposed faces of the observed cells with p in `range`, counted directly from the grid: faces
/// toward a cell that is not selected (what buildCellFaceMesh must produce).
inline std::size_t exposedFaces(const VoxelGrid& grid,
                                const ProbabilityRange& range = ProbabilityRange{}) {
  std::unordered_set<VoxelKey, VoxelKeyHash> selected;
  grid.forEachCell([&](const VoxelKey& key, float l) {
    if (range.contains(probabilityOf(l, grid.options().tau)))
      selected.insert(key);
  });
  const VoxelKey steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::size_t faces = 0;
  for (const VoxelKey& key : selected) {
    for (const VoxelKey& step : steps)
      faces += selected.count(key + step) == 0 ? 1 : 0;
  }
  return faces;
}

/// Polygons and points of a mesh file read back through VTK's reader for its extension (.ply,
/// .stl, .obj, .gltf, .glb; glTF files summed over their blocks). Zero for another extension.
struct MeshReadBack {
  /// Polygons (STL and glTF: triangles; PLY and OBJ: the faces as written).
  long long polygons = 0;
  /// Points.
  long long points = 0;
};

/// Reads the mesh file at `path` back (see MeshReadBack).
inline MeshReadBack readMeshBack(const std::string& path) {
  const std::string ext = path.substr(path.rfind('.') + 1);
  MeshReadBack out;
  const auto add = [&out](vtkPolyData* poly) {
    out.polygons += poly->GetNumberOfPolys();
    out.points += poly->GetNumberOfPoints();
  };
  const auto readPoly = [&](auto& reader) {
    reader->SetFileName(path.c_str());
    reader->Update();
    add(reader->GetOutput());
  };
  if (ext == "ply") {
    vtkNew<vtkPLYReader> reader;
    readPoly(reader);
  } else if (ext == "stl") {
    vtkNew<vtkSTLReader> reader;
    readPoly(reader);
  } else if (ext == "obj") {
    vtkNew<vtkOBJReader> reader;
    readPoly(reader);
  } else if (ext == "gltf" || ext == "glb") {
    vtkNew<vtkGLTFReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkCompositeDataIterator* it = reader->GetOutput()->NewIterator();
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
      if (auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
        add(poly);
    }
    it->Delete();
  }
  return out;
}

}  // namespace pvgrid::test
