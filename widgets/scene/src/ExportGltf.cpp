// glTF 2.0 export of a SurfaceMesh, written directly (no render window, no vtkGLTFExporter):
// one mesh with one triangle primitive, POSITION, COLOR_0 (linear RGB floats), _PROBABILITY,
// uint32 indices; one node rotating pvgrid's z-up frame into glTF's y-up frame.

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "ExportBytes.h"
#include "ExportMeshWriters.h"
#include "pvgrid/Error.h"

namespace pvgrid::detail {
namespace {

constexpr int kFloat = 5126;         // GL_FLOAT
constexpr int kUnsignedInt = 5125;   // GL_UNSIGNED_INT
constexpr int kArrayBuffer = 34962;  // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;
constexpr int kTriangles = 4;

/// sRGB (gamma-encoded) to linear, as glTF's COLOR_0 is linear.
float srgbToLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (static_cast<std::uint8_t>(bytes[i]) << 16) |
                            (static_cast<std::uint8_t>(bytes[i + 1]) << 8) |
                            static_cast<std::uint8_t>(bytes[i + 2]);
    text += kAlphabet[(v >> 18) & 63];
    text += kAlphabet[(v >> 12) & 63];
    text += kAlphabet[(v >> 6) & 63];
    text += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size())
      v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    text += kAlphabet[(v >> 18) & 63];
    text += kAlphabet[(v >> 12) & 63];
    text += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    text += '=';
  }
  return text;
}

}  // namespace

void writeGltf(const SurfaceMesh& mesh, const MeshExportOptions& options, bool binary,
               std::ostream& out) {
  const std::size_t n_vertices = mesh.vertices.size();
  const std::size_t n_indices = mesh.triangleCount() * 3;
  const std::size_t position_bytes = n_vertices * 12;
  const std::size_t color_bytes = n_vertices * 12;
  const std::size_t probability_bytes = n_vertices * 4;
  const std::size_t index_bytes = n_indices * 4;
  const std::size_t total = position_bytes + color_bytes + probability_bytes + index_bytes;
  if (total > std::numeric_limits<std::uint32_t>::max() - 4096)
    throw InvalidArgument("the mesh is too large for one glTF buffer (4 GiB)");

  std::string buffer;
  buffer.reserve(total);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const Eigen::Vector3f& v : mesh.vertices) {
    appendF32(buffer, v.x());
    appendF32(buffer, v.y());
    appendF32(buffer, v.z());
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (std::size_t v = 0; v < n_vertices; ++v) {
    const Rgb c = sampleColorMap(options.color_map, mesh.probability[v]);
    appendF32(buffer, srgbToLinear(c.r));
    appendF32(buffer, srgbToLinear(c.g));
    appendF32(buffer, srgbToLinear(c.b));
  }
  float p_lo = std::numeric_limits<float>::max();
  float p_hi = std::numeric_limits<float>::lowest();
  for (float p : mesh.probability) {
    appendF32(buffer, p);
    p_lo = std::min(p_lo, p);
    p_hi = std::max(p_hi, p);
  }
  std::uint32_t max_index = 0;
  const std::size_t faces = mesh.faceCount();
  for (std::size_t f = 0; f < faces; ++f) {
    const std::uint32_t* face = mesh.indices.data() + f * mesh.face_size;
    for (int t = 0; t + 2 < mesh.face_size; ++t) {
      for (std::uint32_t index : {face[0], face[t + 1], face[t + 2]}) {
        appendU32(buffer, index);
        max_index = std::max(max_index, index);
      }
    }
  }

  using nlohmann::ordered_json;
  ordered_json j;
  j["asset"] = {{"version", "2.0"}, {"generator", "pvgrid"}};
  j["extras"] = {{"units", "metres"},
                 {"source_frame", "pvgrid world, z up; the node rotates it to glTF's y up"},
                 {"color", std::string(colorMapName(options.color_map)) +
                               "(p), p = occupancy probability in [0, 1]"}};
  j["scene"] = 0;
  j["scenes"] = ordered_json::array({{{"nodes", {0}}}});
  // -90 degrees about x: (x, y, z) -> (x, z, -y), so pvgrid's z up becomes glTF's y up.
  const double h = std::sqrt(0.5);
  j["nodes"] =
      ordered_json::array({{{"name", "pvgrid map"}, {"mesh", 0}, {"rotation", {-h, 0.0, 0.0, h}}}});
  j["materials"] = ordered_json::array({{{"name", "probability"},
                                         {"pbrMetallicRoughness",
                                          {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}},
                                           {"metallicFactor", 0.0},
                                           {"roughnessFactor", 1.0}}},
                                         {"doubleSided", true}}});
  j["meshes"] = ordered_json::array(
      {{{"name", "pvgrid map"},
        {"primitives", ordered_json::array(
                           {{{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}, {"_PROBABILITY", 2}}},
                             {"indices", 3},
                             {"material", 0},
                             {"mode", kTriangles}}})}}});
  const std::size_t offsets[4] = {0, position_bytes, position_bytes + color_bytes,
                                  position_bytes + color_bytes + probability_bytes};
  const std::size_t lengths[4] = {position_bytes, color_bytes, probability_bytes, index_bytes};
  j["bufferViews"] = ordered_json::array();
  for (int v = 0; v < 4; ++v) {
    j["bufferViews"].push_back({{"buffer", 0},
                                {"byteOffset", offsets[v]},
                                {"byteLength", lengths[v]},
                                {"target", v < 3 ? kArrayBuffer : kElementArrayBuffer}});
  }
  j["accessors"] = ordered_json::array(
      {{{"bufferView", 0},
        {"componentType", kFloat},
        {"count", n_vertices},
        {"type", "VEC3"},
        {"min", {lo.x(), lo.y(), lo.z()}},
        {"max", {hi.x(), hi.y(), hi.z()}}},
       {{"bufferView", 1}, {"componentType", kFloat}, {"count", n_vertices}, {"type", "VEC3"}},
       {{"bufferView", 2},
        {"componentType", kFloat},
        {"count", n_vertices},
        {"type", "SCALAR"},
        {"min", {p_lo}},
        {"max", {p_hi}}},
       {{"bufferView", 3},
        {"componentType", kUnsignedInt},
        {"count", n_indices},
        {"type", "SCALAR"},
        {"min", {0}},
        {"max", {max_index}}}});

  if (!binary) {
    j["buffers"] =
        ordered_json::array({{{"byteLength", buffer.size()},
                              {"uri", "data:application/octet-stream;base64," + base64(buffer)}}});
    const std::string text = j.dump(1) + "\n";
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    return;
  }
  j["buffers"] = ordered_json::array({{{"byteLength", buffer.size()}}});
  std::string json = j.dump();
  while (json.size() % 4 != 0)
    json += ' ';
  while (buffer.size() % 4 != 0)
    buffer += '\0';
  std::string header;
  appendU32(header, 0x46546C67u);  // "glTF"
  appendU32(header, 2);
  appendU32(header, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + buffer.size()));
  appendU32(header, static_cast<std::uint32_t>(json.size()));
  appendU32(header, 0x4E4F534Au);  // "JSON"
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  out.write(json.data(), static_cast<std::streamsize>(json.size()));
  std::string bin_header;
  appendU32(bin_header, static_cast<std::uint32_t>(buffer.size()));
  appendU32(bin_header, 0x004E4942u);  // "BIN\0"
  out.write(bin_header.data(), static_cast<std::streamsize>(bin_header.size()));
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

}  // namespace pvgrid::detail
