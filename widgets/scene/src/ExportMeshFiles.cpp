// Mesh files: the format by extension, PLY, STL and OBJ writers, and the atomic writeMesh.

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "ExportBytes.h"
#include "ExportMeshWriters.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"

namespace pvgrid {
namespace detail {
namespace {

/// Writes `bytes` once it grew past about 4 MB (and always when `last`).
void flushIfLarge(std::string& bytes, std::ostream& out, bool last = false) {
  if (last || bytes.size() > (1u << 22)) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.clear();
  }
}

std::uint8_t toByte(double channel) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

/// Appends the shortest text that reads back to the same float.
void appendFloat(std::string& text, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  text.append(buffer, result.ptr);
}

/// Calls f(a, b, c) for every triangle, quads split along their first diagonal.
template <class F>
void forEachTriangle(const SurfaceMesh& mesh, F&& f) {
  const std::size_t faces = mesh.faceCount();
  const auto& ix = mesh.indices;
  for (std::size_t n = 0; n < faces; ++n) {
    const std::size_t base = n * mesh.face_size;
    for (int t = 0; t + 2 < mesh.face_size; ++t)
      f(ix[base], ix[base + t + 1], ix[base + t + 2]);
  }
}

}  // namespace

std::vector<std::uint8_t> vertexColors(const SurfaceMesh& mesh, ColorMapName color_map) {
  std::vector<std::uint8_t> rgb(mesh.vertices.size() * 3);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Rgb c = sampleColorMap(color_map, mesh.probability[v]);
    rgb[3 * v] = toByte(c.r);
    rgb[3 * v + 1] = toByte(c.g);
    rgb[3 * v + 2] = toByte(c.b);
  }
  return rgb;
}

void writePly(const SurfaceMesh& mesh, const MeshExportOptions& options, std::ostream& out) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\n"
      "comment pvgrid mesh: p = occupancy probability, colour = " +
      std::string(colorMapName(options.color_map)) +
      "(p) over [0, 1]\n"
      "element vertex " +
      std::to_string(mesh.vertices.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float p\n"
      "element face " +
      std::to_string(mesh.faceCount()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  const std::vector<std::uint8_t> rgb = vertexColors(mesh, options.color_map);
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    appendF32(bytes, mesh.vertices[v].x());
    appendF32(bytes, mesh.vertices[v].y());
    appendF32(bytes, mesh.vertices[v].z());
    appendU8(bytes, rgb[3 * v]);
    appendU8(bytes, rgb[3 * v + 1]);
    appendU8(bytes, rgb[3 * v + 2]);
    appendF32(bytes, mesh.probability[v]);
    flushIfLarge(bytes, out);
  }
  const std::size_t faces = mesh.faceCount();
  for (std::size_t n = 0; n < faces; ++n) {
    appendU8(bytes, static_cast<std::uint8_t>(mesh.face_size));
    for (int i = 0; i < mesh.face_size; ++i)
      appendU32(bytes, mesh.indices[n * mesh.face_size + i]);
    flushIfLarge(bytes, out);
  }
  flushIfLarge(bytes, out, true);
}

void writeStl(const SurfaceMesh& mesh, std::ostream& out) {
  std::string bytes = "pvgrid mesh (binary STL, metres, no colours)";
  bytes.resize(80, ' ');
  const std::size_t triangles = mesh.triangleCount();
  if (triangles > 0xFFFFFFFFu)
    throw InvalidArgument("the mesh has more triangles than binary STL can hold (2^32 - 1)");
  appendU32(bytes, static_cast<std::uint32_t>(triangles));
  forEachTriangle(mesh, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Eigen::Vector3f& pa = mesh.vertices[a];
    const Eigen::Vector3f& pb = mesh.vertices[b];
    const Eigen::Vector3f& pc = mesh.vertices[c];
    Eigen::Vector3f normal = (pb - pa).cross(pc - pa);
    const float length = normal.norm();
    normal = length > 0.0f ? Eigen::Vector3f(normal / length) : Eigen::Vector3f::Zero();
    const Eigen::Vector3f* corners[4] = {&normal, &pa, &pb, &pc};
    for (const Eigen::Vector3f* p : corners) {
      appendF32(bytes, p->x());
      appendF32(bytes, p->y());
      appendF32(bytes, p->z());
    }
    appendU16(bytes, 0);
    flushIfLarge(bytes, out);
  });
  flushIfLarge(bytes, out, true);
}

void writeObj(const SurfaceMesh& mesh, std::ostream& out) {
  std::string text = "# pvgrid mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
                     std::to_string(mesh.faceCount()) +
                     " faces, metres, z up (OBJ holds no vertex colours)\n";
  for (const Eigen::Vector3f& v : mesh.vertices) {
    text += "v ";
    appendFloat(text, v.x());
    text += ' ';
    appendFloat(text, v.y());
    text += ' ';
    appendFloat(text, v.z());
    text += '\n';
    flushIfLarge(text, out);
  }
  const std::size_t faces = mesh.faceCount();
  for (std::size_t n = 0; n < faces; ++n) {
    text += 'f';
    for (int i = 0; i < mesh.face_size; ++i) {
      text += ' ';
      text += std::to_string(mesh.indices[n * mesh.face_size + i] + 1);
    }
    text += '\n';
    flushIfLarge(text, out);
  }
  flushIfLarge(text, out, true);
}

}  // namespace detail

MeshFormat meshFormatOfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".ply")
    return MeshFormat::Ply;
  if (ext == ".stl")
    return MeshFormat::Stl;
  if (ext == ".obj")
    return MeshFormat::Obj;
  if (ext == ".gltf")
    return MeshFormat::Gltf;
  if (ext == ".glb")
    return MeshFormat::Glb;
  throw InvalidArgument("unknown mesh format '" + (ext.empty() ? std::string("(none)") : ext) +
                        "' of '" + path + "' (valid: .ply, .stl, .obj, .gltf, .glb)");
}

const char* meshFormatName(MeshFormat format) {
  switch (format) {
    case MeshFormat::Ply:
      return "PLY";
    case MeshFormat::Stl:
      return "STL";
    case MeshFormat::Obj:
      return "OBJ";
    case MeshFormat::Gltf:
      return "glTF";
    case MeshFormat::Glb:
      return "GLB";
  }
  return "?";
}

bool meshFormatHasColors(MeshFormat format) {
  return format == MeshFormat::Ply || format == MeshFormat::Gltf || format == MeshFormat::Glb;
}

void writeMesh(const SurfaceMesh& mesh, const std::string& path, const MeshExportOptions& options) {
  const MeshFormat format = meshFormatOfPath(path);
  if (mesh.empty())
    throw InvalidArgument("cannot write an empty mesh to '" + path + "'");
  if ((mesh.face_size != 3 && mesh.face_size != 4) || mesh.indices.size() % mesh.face_size != 0 ||
      mesh.probability.size() != mesh.vertices.size() ||
      *std::max_element(mesh.indices.begin(), mesh.indices.end()) >= mesh.vertices.size()) {
    throw InvalidArgument("inconsistent mesh for '" + path + "'");
  }
  const bool binary = format != MeshFormat::Obj && format != MeshFormat::Gltf;
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        switch (format) {
          case MeshFormat::Ply:
            detail::writePly(mesh, options, out);
            break;
          case MeshFormat::Stl:
            detail::writeStl(mesh, out);
            break;
          case MeshFormat::Obj:
            detail::writeObj(mesh, out);
            break;
          case MeshFormat::Gltf:
          case MeshFormat::Glb:
            detail::writeGltf(mesh, options, format == MeshFormat::Glb, out);
            break;
        }
      },
      binary);
}

}  // namespace pvgrid
