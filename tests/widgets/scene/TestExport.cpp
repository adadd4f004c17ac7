#include <QtTest>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <vtkCellArray.h>
#include <vtkCompositeDataIterator.h>
#include <vtkDataArray.h>
#include <vtkGLTFReader.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLImageDataReader.h>
#include <nlohmann/json.hpp>

#include "ExportReadBack.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/scene/ColorMap.h"
#include "pvgrid/scene/Export.h"

using namespace pvgrid;
using pvgrid::test::base64Decode;
using pvgrid::test::f32At;
using pvgrid::test::readAll;
using pvgrid::test::u32At;

namespace {

constexpr double kResolution = 0.05;

/// Log-odds of a cell with probability p (tau = 1).
float logOdds(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

/// A grid holding `cells` (key, p) at 5 cm.
VoxelGrid gridOf(const std::vector<std::pair<VoxelKey, double>>& cells) {
  OccupancyOptions options;
  options.resolution = kResolution;
  VoxelGrid grid(options);
  for (const auto& [key, p] : cells)
    grid.setLogOdds(key, logOdds(p));
  return grid;
}

/// Two face-adjacent occupied cells along x (10 exposed faces).
VoxelGrid pairGrid(double p0 = 0.9, double p1 = 0.9) {
  return gridOf({{{0, 0, 0}, p0}, {{1, 0, 0}, p1}});
}

/// Checks a glTF document against its binary buffer: views inside the buffer, accessor counts,
/// indices in range, positions inside the accessor's min/max.
void checkGltf(const nlohmann::json& j, const std::string& buffer, std::size_t vertices,
               std::size_t triangles) {
  QCOMPARE(j["asset"]["version"].get<std::string>(), std::string("2.0"));
  QVERIFY(buffer.size() >= j["buffers"][0]["byteLength"].get<std::size_t>());
  for (const auto& view : j["bufferViews"]) {
    QVERIFY(view["byteOffset"].get<std::size_t>() + view["byteLength"].get<std::size_t>() <=
            j["buffers"][0]["byteLength"].get<std::size_t>());
    QCOMPARE(view["byteOffset"].get<std::size_t>() % 4, std::size_t(0));
  }
  const auto& primitive = j["meshes"][0]["primitives"][0];
  QCOMPARE(primitive["mode"].get<int>(), 4);
  const auto& attributes = primitive["attributes"];
  QVERIFY(attributes.contains("POSITION"));
  QVERIFY(attributes.contains("COLOR_0"));
  const auto& position = j["accessors"][attributes["POSITION"].get<int>()];
  const auto& color = j["accessors"][attributes["COLOR_0"].get<int>()];
  const auto& index = j["accessors"][primitive["indices"].get<int>()];
  QCOMPARE(position["count"].get<std::size_t>(), vertices);
  QCOMPARE(color["count"].get<std::size_t>(), vertices);
  QCOMPARE(position["type"].get<std::string>(), std::string("VEC3"));
  QCOMPARE(index["count"].get<std::size_t>(), triangles * 3);
  QCOMPARE(index["componentType"].get<int>(), 5125);
  const auto& pview = j["bufferViews"][position["bufferView"].get<int>()];
  QCOMPARE(pview["byteLength"].get<std::size_t>(), vertices * 12);
  const auto& iview = j["bufferViews"][index["bufferView"].get<int>()];
  QCOMPARE(iview["byteLength"].get<std::size_t>(), triangles * 12);
  const std::size_t pbase = pview["byteOffset"].get<std::size_t>();
  for (std::size_t v = 0; v < vertices; ++v) {
    for (int a = 0; a < 3; ++a) {
      const float x = f32At(buffer, pbase + 12 * v + 4 * a);
      QVERIFY(x >= position["min"][a].get<float>() && x <= position["max"][a].get<float>());
    }
  }
  const std::size_t ibase = iview["byteOffset"].get<std::size_t>();
  for (std::size_t i = 0; i < triangles * 3; ++i)
    QVERIFY(u32At(buffer, ibase + 4 * i) < vertices);
  // Colours: linear RGB in [0, 1].
  const auto& cview = j["bufferViews"][color["bufferView"].get<int>()];
  for (std::size_t v = 0; v < vertices * 3; ++v) {
    const float c = f32At(buffer, cview["byteOffset"].get<std::size_t>() + 4 * v);
    QVERIFY(c >= 0.0f && c <= 1.0f);
  }
}

/// Reads a glTF file through VTK's reader: triangles, points with a COLOR_0 array, and the
/// bounds after the node's transform.
void readGltfWithVtk(const std::string& path, vtkIdType& triangles, vtkIdType& points,
                     bool& has_colors, double bounds[6]) {
  vtkNew<vtkGLTFReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  triangles = 0;
  points = 0;
  has_colors = true;
  vtkMultiBlockDataSet* blocks = reader->GetOutput();
  vtkCompositeDataIterator* it = blocks->NewIterator();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    if (!poly)
      continue;
    triangles += poly->GetNumberOfPolys();
    points += poly->GetNumberOfPoints();
    has_colors = has_colors && poly->GetPointData()->GetArray("COLOR_0") != nullptr;
    poly->GetBounds(bounds);
  }
  it->Delete();
}

}  // namespace

class TestExport : public QObject {
  Q_OBJECT
 private slots:
  void twoAdjacentCellsGiveTenQuads() {
    const SurfaceMesh mesh = buildCellFaceMesh(pairGrid(), ProbabilityRange{});
    QCOMPARE(mesh.face_size, 4);
    QCOMPARE(mesh.faceCount(), std::size_t(10));
    QCOMPARE(mesh.triangleCount(), std::size_t(20));
    // Equal p: the four corners of the shared face are shared too.
    QCOMPARE(mesh.vertices.size(), std::size_t(12));
    for (float p : mesh.probability)
      QCOMPARE(p, 0.9f);
  }
  void cellsOfDifferentProbabilityShareNoVertex() {
    const SurfaceMesh mesh = buildCellFaceMesh(pairGrid(0.7, 0.9), ProbabilityRange{});
    QCOMPARE(mesh.faceCount(), std::size_t(10));
    QCOMPARE(mesh.vertices.size(), std::size_t(16));
    std::multiset<float> ps(mesh.probability.begin(), mesh.probability.end());
    QCOMPARE(ps.count(0.7f), std::size_t(8));
    QCOMPARE(ps.count(0.9f), std::size_t(8));
  }
  void thresholdSelectsTheClosedRange() {
    const VoxelGrid grid = gridOf({{{0, 0, 0}, 0.3}, {{2, 0, 0}, 0.5}, {{4, 0, 0}, 0.8}});
    QCOMPARE(buildCellFaceMesh(grid, parseCellThreshold("occupied")).faceCount(), std::size_t(6));
    QCOMPARE(buildCellFaceMesh(grid, parseCellThreshold("0:1")).faceCount(), std::size_t(18));
    QCOMPARE(selectCells(grid, parseCellThreshold("0.25:0.5")).size(), std::size_t(2));
    QVERIFY(anyCellSelected(grid, parseCellThreshold("0.25:0.5")));
    QVERIFY(!anyCellSelected(grid, parseCellThreshold("0.9:1")));
    QVERIFY(!anyCellSelected(grid, parseCellThreshold("0:1"), -1.0));  // all above z = -1 m
    QVERIFY(buildCellFaceMesh(grid, parseCellThreshold("0.9:1")).empty());
  }
  void badThresholdsAreRejected() {
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.8:0.2"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.5"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.5:1.5"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("a:b"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(parseCellThreshold("0.2:0.8x"), InvalidArgument);
    try {
      parseCellThreshold("0.8:0.2");
    } catch (const InvalidArgument& e) {
      QCOMPARE(QString(e.what()), QString("--threshold 0.8:0.2: P_MIN 0.8 is greater than "
                                          "P_MAX 0.2"));
    }
  }
  void meshFormatFollowsTheExtension() {
    QCOMPARE(meshFormatOfPath("a/b.PLY"), MeshFormat::Ply);
    QCOMPARE(meshFormatOfPath("b.stl"), MeshFormat::Stl);
    QCOMPARE(meshFormatOfPath("b.obj"), MeshFormat::Obj);
    QCOMPARE(meshFormatOfPath("b.gltf"), MeshFormat::Gltf);
    QCOMPARE(meshFormatOfPath("b.glb"), MeshFormat::Glb);
    QVERIFY_EXCEPTION_THROWN(meshFormatOfPath("b.vtk"), InvalidArgument);
    QVERIFY_EXCEPTION_THROWN(meshFormatOfPath("noextension"), InvalidArgument);
    QVERIFY(meshFormatHasColors(MeshFormat::Ply));
    QVERIFY(!meshFormatHasColors(MeshFormat::Stl));
    QVERIFY(!meshFormatHasColors(MeshFormat::Obj));
  }
  void stlOfTwoCellsReadsBackAsTwentyTriangles() {
    const std::string path = test::temporaryDirectory("export-stl") + "/pair.stl";
    writeMesh(buildCellFaceMesh(pairGrid(), ProbabilityRange{}), path);
    QCOMPARE(readAll(path).size(), std::size_t(84 + 20 * 50));
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    QCOMPARE(poly->GetNumberOfPolys(), vtkIdType(20));
    double b[6];
    poly->GetBounds(b);
    QCOMPARE(b[0], 0.0);
    QVERIFY(std::abs(b[1] - 0.1) < 1e-6);
    QVERIFY(std::abs(b[3] - 0.05) < 1e-6 && std::abs(b[5] - 0.05) < 1e-6);
  }
  void plyHoldsQuadsColoursAndProbability() {
    const std::string path = test::temporaryDirectory("export-ply") + "/pair.ply";
    writeMesh(buildCellFaceMesh(pairGrid(0.7, 0.9), ProbabilityRange{}), path);
    const std::string bytes = readAll(path);
    QVERIFY(bytes.find("property uchar red\nproperty uchar green\nproperty uchar blue\n"
                       "property float p\n") != std::string::npos);
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    QCOMPARE(poly->GetNumberOfPolys(), vtkIdType(10));
    QCOMPARE(poly->GetNumberOfPoints(), vtkIdType(16));
    vtkDataArray* rgb = poly->GetPointData()->GetArray("RGB");
    QVERIFY(rgb != nullptr);
    QCOMPARE(rgb->GetNumberOfComponents(), 3);
    // Every vertex is viridis(0.7) or viridis(0.9), eight of each.
    std::map<int, int> by_red;
    for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i)
      ++by_red[static_cast<int>(rgb->GetComponent(i, 0))];
    const int red7 =
        static_cast<int>(std::lround(sampleColorMap(ColorMapName::Viridis, 0.7).r * 255));
    const int red9 =
        static_cast<int>(std::lround(sampleColorMap(ColorMapName::Viridis, 0.9).r * 255));
    QCOMPARE(by_red[red7], 8);
    QCOMPARE(by_red[red9], 8);
    // Each quad is a face of four vertices.
    vtkNew<vtkIdList> ids;
    poly->GetPolys()->GetCellAtId(0, ids);
    QCOMPARE(ids->GetNumberOfIds(), vtkIdType(4));
  }
  void objOfTwoCellsReadsBackTenQuads() {
    const std::string path = test::temporaryDirectory("export-obj") + "/pair.obj";
    writeMesh(buildCellFaceMesh(pairGrid(), ProbabilityRange{}), path);
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    QCOMPARE(poly->GetNumberOfPolys(), vtkIdType(10));
    QCOMPARE(poly->GetNumberOfPoints(), vtkIdType(12));
  }
  void gltfEmbedsAConsistentBuffer() {
    const std::string path = test::temporaryDirectory("export-gltf") + "/pair.gltf";
    const SurfaceMesh mesh = buildCellFaceMesh(pairGrid(0.7, 0.9), ProbabilityRange{});
    writeMesh(mesh, path);
    const nlohmann::json j = nlohmann::json::parse(readAll(path));
    const std::string uri = j["buffers"][0]["uri"].get<std::string>();
    const std::string prefix = "data:application/octet-stream;base64,";
    QCOMPARE(uri.substr(0, prefix.size()), prefix);
    const std::string buffer = base64Decode(uri.substr(prefix.size()));
    QCOMPARE(buffer.size(), j["buffers"][0]["byteLength"].get<std::size_t>());
    checkGltf(j, buffer, 16, 20);
  }
  void glbHasHeaderJsonAndBinaryChunks() {
    const std::string path = test::temporaryDirectory("export-glb") + "/pair.glb";
    writeMesh(buildCellFaceMesh(pairGrid(), ProbabilityRange{}), path);
    const std::string bytes = readAll(path);
    QCOMPARE(bytes.substr(0, 4), std::string("glTF"));
    QCOMPARE(u32At(bytes, 4), 2u);
    QCOMPARE(static_cast<std::size_t>(u32At(bytes, 8)), bytes.size());
    const std::uint32_t json_length = u32At(bytes, 12);
    QCOMPARE(bytes.substr(16, 4), std::string("JSON"));
    QCOMPARE(json_length % 4, 0u);
    const nlohmann::json j = nlohmann::json::parse(bytes.substr(20, json_length));
    const std::size_t bin = 20 + json_length;
    QCOMPARE(bytes.substr(bin + 4, 4), std::string("BIN\0", 4));
    const std::uint32_t bin_length = u32At(bytes, bin);
    QCOMPARE(bin + 8 + bin_length, bytes.size());
    checkGltf(j, bytes.substr(bin + 8, bin_length), 12, 20);
  }
  void vtksGltfReaderSeesTheMeshInYUp() {
    const std::string dir = test::temporaryDirectory("export-gltf-vtk");
    for (const char* name : {"/pair.gltf", "/pair.glb"}) {
      const std::string path = dir + name;
      writeMesh(buildCellFaceMesh(pairGrid(), ProbabilityRange{}), path);
      vtkIdType triangles = 0;
      vtkIdType points = 0;
      bool has_colors = false;
      double b[6] = {0, 0, 0, 0, 0, 0};
      readGltfWithVtk(path, triangles, points, has_colors, b);
      QCOMPARE(triangles, vtkIdType(20));
      QCOMPARE(points, vtkIdType(12));
      QVERIFY(has_colors);
      // (x, y, z) -> (x, z, -y): the pair along x, its height along glTF's y.
      const double want[6] = {0.0, 0.1, 0.0, 0.05, -0.05, 0.0};
      for (int i = 0; i < 6; ++i)
        QVERIFY2(std::abs(b[i] - want[i]) < 1e-6,
                 qPrintable(QString("bound %1: %2").arg(i).arg(b[i])));
    }
  }
  void volumeReadsBackAsTheDenseExport() {
    // Cells (0..2, 0, 0..1) with a gap at (1, 0, 1): unknown inside the bounds.
    const VoxelGrid grid = gridOf({{{0, 0, 0}, 0.2},
                                   {{1, 0, 0}, 0.6},
                                   {{2, 0, 0}, 0.9},
                                   {{0, 0, 1}, 0.3},
                                   {{2, 0, 1}, 0.7},
                                   {{1, 1, 1}, 0.4}});
    const DenseVolume volume = exportObservedVolume(grid);
    const std::string path = test::temporaryDirectory("export-vti") + "/v.vti";
    writeVolumeVti(volume, path);
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    QCOMPARE(dims[0], 3);
    QCOMPARE(dims[1], 2);
    QCOMPARE(dims[2], 2);
    double spacing[3];
    image->GetSpacing(spacing);
    QCOMPARE(spacing[0], kResolution);
    QCOMPARE(spacing[2], kResolution);
    double origin[3];
    image->GetOrigin(origin);
    QCOMPARE(origin[0], 0.5 * kResolution);
    QCOMPARE(origin[2], 0.5 * kResolution);
    vtkDataArray* p = image->GetPointData()->GetArray("p");
    vtkDataArray* unknown = image->GetPointData()->GetArray("unknown");
    QVERIFY(p && unknown);
    QCOMPARE(p->GetNumberOfTuples(), vtkIdType(12));
    for (vtkIdType i = 0; i < 12; ++i) {
      QCOMPARE(static_cast<float>(p->GetComponent(i, 0)), volume.probability[i]);
      QCOMPARE(static_cast<int>(unknown->GetComponent(i, 0)), int(volume.unknown[i]));
    }
    QCOMPARE(volume.unknownCount(), std::size_t(6));
    // Cell (1, 0, 1) is the gap: unknown, at the prior.
    const vtkIdType gap = 1 + 3 * (0 + 2 * 1);
    QCOMPARE(unknown->GetComponent(gap, 0), 1.0);
    QCOMPARE(p->GetComponent(gap, 0), 0.5);
    QCOMPARE(static_cast<float>(p->GetComponent(2, 0)),
             static_cast<float>(grid.probability(VoxelKey{2, 0, 0})));
  }
  void cellsCsvListsTheSelectionInKeyOrder() {
    const VoxelGrid grid = gridOf({{{3, -1, 2}, 0.8},
                                   {{-2, 0, 0}, 0.95},
                                   {{0, 0, 0}, 0.3},
                                   {{1, 0, 0}, 0.75},
                                   {{0, 5, -1}, 0.7}});
    const std::vector<VoxelKey> cells = selectCells(grid, parseCellThreshold("0.69:1"));
    const std::string path = test::temporaryDirectory("export-csv") + "/cells.csv";
    writeCellsCsv(grid, cells, path);
    const std::vector<std::string> rows = test::textLines(readAll(path));
    QCOMPARE(rows.size(), std::size_t(5));
    QCOMPARE(rows[0], std::string("x,y,z,p"));
    // z, then y, then x.
    QCOMPARE(rows[1], std::string("0.025000,0.275000,-0.025000,0.700000"));
    QCOMPARE(rows[2], std::string("-0.075000,0.025000,0.025000,0.950000"));
    QCOMPARE(rows[3], std::string("0.075000,0.025000,0.025000,0.750000"));
    QCOMPARE(rows[4], std::string("0.175000,-0.025000,0.125000,0.800000"));
  }
  void isoSurfaceOfACubeIsClosedAtTheLevel() {
    std::vector<std::pair<VoxelKey, double>> cells;
    for (int z = 0; z < 3; ++z)
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x)
          cells.push_back({{x, y, z}, 0.9});
    const SurfaceMesh mesh = buildIsoSurfaceMesh(gridOf(cells), 0.7);
    QCOMPARE(mesh.face_size, 3);
    QVERIFY(mesh.faceCount() > 20);
    for (float p : mesh.probability)
      QCOMPARE(p, 0.7f);
    // Closed: every edge is used by exactly two triangles.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (std::size_t f = 0; f < mesh.faceCount(); ++f) {
      for (int e = 0; e < 3; ++e) {
        std::uint32_t a = mesh.indices[3 * f + e];
        std::uint32_t b = mesh.indices[3 * f + (e + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    for (const auto& [edge, count] : edges)
      QCOMPARE(count, 2);
    // Inside the padded lattice, around the cube of cells 0..0.15 m.
    for (const Eigen::Vector3f& v : mesh.vertices)
      QVERIFY((v.array() > -0.05f).all() && (v.array() < 0.2f).all());
    QVERIFY(buildIsoSurfaceMesh(gridOf(cells), 0.95).empty());
    QVERIFY_EXCEPTION_THROWN(buildIsoSurfaceMesh(gridOf(cells), 1.0), InvalidArgument);
  }
  void failedWriteLeavesTheOldFile() {
    const std::string dir = test::temporaryDirectory("export-atomic");
    const std::string path = dir + "/pair.ply";
    {
      std::ofstream old(path);
      old << "old";
    }
    QVERIFY_EXCEPTION_THROWN(writeMesh(SurfaceMesh{}, path), InvalidArgument);
    QCOMPARE(readAll(path), std::string("old"));
    QCOMPARE(QDir(QString::fromStdString(dir)).entryList(QDir::Files).size(), 1);
  }
};

QTEST_APPLESS_MAIN(TestExport)
#include "TestExport.moc"
