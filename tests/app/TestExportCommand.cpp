#include <QtTest>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkXMLImageDataReader.h>

#ifdef PVGRID_HAVE_OCTOMAP
#include <octomap/OcTree.h>
#endif

#include "ExportReadBack.h"
#include "RunPvgrid.h"
#include "TestData.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/io/PointCloudFile.h"
#include "pvgrid/map/MapFile.h"

using namespace pvgrid;
using pvgrid::test::CliRun;
using pvgrid::test::readAll;
using pvgrid::test::runPvgrid;
using pvgrid::test::u32At;

namespace {

/// Valid returns of sample_data/box-room (sample_data/README.md).
constexpr std::size_t kSamplePoints = 1562227;

QStringList temporaryFiles(const QString& dir) {
  return QDir(dir).entryList({"*.tmp-*"}, QDir::Files);
}

}  // namespace

class TestExportCommand : public QObject {
  Q_OBJECT

  QString dir_;
  CliRun first_;
  std::string pvg_;

  std::string file(const char* name) const { return (dir_ + "/" + name).toStdString(); }

 private slots:
  void initTestCase() {
    dir_ = QString::fromStdString(pvgrid::test::temporaryDirectory("export-cli"));
    const QString input = QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room"));
    first_ = runPvgrid({"export", input, "--resolution", "0.2", "--map", dir_ + "/m.pvg", "--mesh",
                        dir_ + "/faces.stl", "--volume", dir_ + "/v.vti", "--cloud",
                        dir_ + "/c.pcd", "--cells", dir_ + "/occupied.csv"});
    pvg_ = file("m.pvg");
  }
  void writesEveryOutputOfOneRun() {
    QCOMPARE(first_.exit_status, QProcess::NormalExit);
    QVERIFY2(first_.exit_code == 0, qPrintable(first_.err));
    const QStringList lines = first_.out.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 6);
    QVERIFY(lines[0].startsWith("map: 0.2 m, crisp, "));
    QVERIFY(lines[0].endsWith("built from 8 stops"));
    for (int i = 1; i < 6; ++i)
      QVERIFY2(lines[i].startsWith("wrote "), qPrintable(lines[i]));
    // Not a terminal: no progress bar, nothing on stderr; no temporary file left behind.
    QCOMPARE(first_.err, QString());
    QCOMPARE(temporaryFiles(dir_), QStringList());
  }
  void stlHoldsTwoTrianglesPerExposedFace() {
    const VoxelGrid grid = loadMap(pvg_);
    const std::size_t faces = test::exposedFaces(grid);
    QVERIFY(faces > 1000);
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(file("faces.stl").c_str());
    reader->Update();
    QCOMPARE(static_cast<std::size_t>(reader->GetOutput()->GetNumberOfPolys()), 2 * faces);
    QCOMPARE(readAll(file("faces.stl")).size(), 84 + 2 * faces * 50);
  }
  void cellsCsvIsTheOccupiedSelectionInKeyOrder() {
    const VoxelGrid grid = loadMap(pvg_);
    std::vector<VoxelKey> expected;
    grid.forEachCell([&](const VoxelKey& key, float l) {
      if (grid.stateOfLogOdds(l) == CellState::Occupied)
        expected.push_back(key);
    });
    std::sort(expected.begin(), expected.end());
    std::istringstream in(readAll(file("occupied.csv")));
    std::string line;
    std::getline(in, line);
    QCOMPARE(line, std::string("x,y,z,p"));
    std::size_t n = 0;
    while (std::getline(in, line)) {
      QVERIFY(n < expected.size());
      double x, y, z, p;
      char c1, c2, c3;
      std::istringstream row(line);
      row >> x >> c1 >> y >> c2 >> z >> c3 >> p;
      const Eigen::Vector3d centre = grid.centerOf(expected[n]);
      QVERIFY2(std::abs(x - centre.x()) < 1e-6 && std::abs(y - centre.y()) < 1e-6 &&
                   std::abs(z - centre.z()) < 1e-6,
               line.c_str());
      QVERIFY(std::abs(p - grid.probability(expected[n])) <= 5e-7);
      QCOMPARE(line.substr(line.rfind(',') + 1).size(), std::size_t(8));  // 0.xxxxxx
      ++n;
    }
    QCOMPARE(n, expected.size());
    QCOMPARE(n, grid.counts().occupied);
  }
  void volumeIsTheDenseExport() {
    const VoxelGrid grid = loadMap(pvg_);
    const DenseVolume volume = exportObservedVolume(grid);
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file("v.vti").c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    for (int a = 0; a < 3; ++a)
      QCOMPARE(dims[a], volume.lattice.dims[a]);
    double spacing[3], origin[3];
    image->GetSpacing(spacing);
    image->GetOrigin(origin);
    for (int a = 0; a < 3; ++a) {
      QCOMPARE(spacing[a], 0.2);
      QCOMPARE(origin[a], volume.lattice.origin[a]);
      QCOMPARE(origin[a], grid.centerOf(grid.bounds().min)[a]);
    }
    vtkDataArray* p = image->GetPointData()->GetArray("p");
    vtkDataArray* unknown = image->GetPointData()->GetArray("unknown");
    QVERIFY(p && unknown);
    QCOMPARE(static_cast<std::size_t>(p->GetNumberOfTuples()), volume.probability.size());
    std::size_t unknown_count = 0;
    for (vtkIdType i = 0; i < p->GetNumberOfTuples(); ++i) {
      QCOMPARE(static_cast<float>(p->GetComponent(i, 0)), volume.probability[i]);
      QCOMPARE(static_cast<int>(unknown->GetComponent(i, 0)), int(volume.unknown[i]));
      unknown_count += unknown->GetComponent(i, 0) != 0 ? 1 : 0;
    }
    QCOMPARE(unknown_count, volume.unknownCount());
    QVERIFY(unknown_count > 0 && unknown_count < volume.probability.size());
  }
  void cloudHoldsEveryPointOfEveryStop() {
    const Cloud cloud = readPointCloud(file("c.pcd"));
    QCOMPARE(cloud.hitCount(), kSamplePoints);
    // World frame: the stops lie inside the 8 x 6 x 2.6 m room, up to odometry drift.
    const Aabb bounds = cloud.hitBounds();
    QVERIFY(bounds.min.z() > -0.3 && bounds.max.z() < 2.9);
    QVERIFY(bounds.max.x() - bounds.min.x() > 7.0);
  }
  void btHoldsTheGridsOccupiedAndFreeCells() {
#ifndef PVGRID_HAVE_OCTOMAP
    QSKIP("pvgrid was built without OctoMap");
#else
    const CliRun run = runPvgrid({"export", QString::fromStdString(pvg_), "--map", dir_ + "/m.bt"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    const VoxelGrid grid = loadMap(pvg_);
    octomap::OcTree tree(0.1);
    QVERIFY(tree.readBinary(file("m.bt")));
    QCOMPARE(tree.getResolution(), 0.2);
    std::size_t occupied = 0;
    std::size_t free = 0;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      const std::size_t edge = std::size_t(1) << (tree.getTreeDepth() - it.getDepth());
      (tree.isNodeOccupied(*it) ? occupied : free) += edge * edge * edge;
    }
    QCOMPARE(occupied, grid.counts().occupied);
    QCOMPARE(free, grid.counts().free);
#endif
  }
  void plyFromAMapFileUsesTheThreshold() {
    const CliRun run = runPvgrid({"export", QString::fromStdString(pvg_), "--mesh",
                                  dir_ + "/low.ply", "--threshold", "0:0.3"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("cell faces of p in [0, 0.3]"), qPrintable(run.out));
    vtkNew<vtkPLYReader> reader;
    reader->SetFileName(file("low.ply").c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    QVERIFY(poly->GetNumberOfPolys() > 1000);
    vtkDataArray* rgb = poly->GetPointData()->GetArray("RGB");
    QVERIFY(rgb && rgb->GetNumberOfComponents() == 3);
    QVERIFY(readAll(file("low.ply")).find("property float p\n") != std::string::npos);
  }
  void isoSurfaceGlbIsAValidContainer() {
    const CliRun run = runPvgrid(
        {"export", QString::fromStdString(pvg_), "--mesh", dir_ + "/iso.glb", "--iso", "0.6"});
    QVERIFY2(run.exit_code == 0, qPrintable(run.err));
    QVERIFY2(run.out.contains("iso-surface p = 0.6, "), qPrintable(run.out));
    const std::string bytes = readAll(file("iso.glb"));
    QCOMPARE(bytes.substr(0, 4), std::string("glTF"));
    QCOMPARE(static_cast<std::size_t>(u32At(bytes, 8)), bytes.size());
    const std::uint32_t json_length = u32At(bytes, 12);
    const QJsonObject j =
        QJsonDocument::fromJson(QByteArray::fromStdString(bytes.substr(20, json_length))).object();
    const QJsonObject primitive =
        j["meshes"].toArray()[0].toObject()["primitives"].toArray()[0].toObject();
    const QJsonArray accessors = j["accessors"].toArray();
    const int vertices = accessors[primitive["attributes"].toObject()["POSITION"].toInt()]
                             .toObject()["count"]
                             .toInt();
    const int indices = accessors[primitive["indices"].toInt()].toObject()["count"].toInt();
    QVERIFY(vertices > 100);
    QVERIFY(indices > 0 && indices % 3 == 0);
    QCOMPARE(accessors[primitive["attributes"].toObject()["COLOR_0"].toInt()]
                 .toObject()["count"]
                 .toInt(),
             vertices);
    // positions, colours (12 bytes each), probability (4) and indices (4 each)
    const auto buffer =
        static_cast<qint64>(j["buffers"].toArray()[0].toObject()["byteLength"].toDouble());
    QCOMPARE(buffer, qint64(vertices) * 28 + qint64(indices) * 4);
    QCOMPARE(static_cast<qint64>(u32At(bytes, 20 + json_length)), buffer);
  }
  void errorsExitWithOneAndAClearMessage() {
    const QString map = QString::fromStdString(pvg_);
    const QString out = dir_ + "/errors";
    QDir().mkpath(out);
    const struct {
      QStringList args;
      QString message;
    } cases[] = {
        {{"--mesh", out + "/a.vtk"}, "unknown mesh format '.vtk'"},
        {{"--cells", out + "/a.csv", "--threshold", "0.8:0.2"}, "P_MIN 0.8 is greater than P_MAX"},
        {{"--cells", out + "/a.csv", "--threshold", "high"}, "--threshold expects P_MIN:P_MAX"},
        {{"--cells", out + "/a.csv", "--threshold", "0.98:1"},
         "no observed cell with p in [0.98, 1]"},
        {{"--mesh", out + "/a.ply", "--iso", "0.99"}, "the iso-surface p = 0.99 is empty"},
        {{"--mesh", out + "/a.ply", "--iso", "1"}, "--iso must lie strictly between 0 and 1"},
        {{"--volume", out + "/a.vtk"}, "unknown format '.vtk' of --volume"},
        {{"--map", out + "/a.map"}, "must end in .pvg, .bt or .ot"},
        {{"--cloud", out + "/a.pcd"}, "is a map file and holds no points"},
        {{"--cells", out + "/a.csv", "--resolution", "0.1"}, "apply to datasets"},
        {{}, "needs at least one output"},
        // The mesh fails after the map's load: the cells CSV of the same run is not written.
        {{"--cells", out + "/a.csv", "--mesh", out + "/a.stl", "--threshold", "0.99:1"},
         "no observed cell"},
        // Every output name is checked before anything is written.
        {{"--cells", out + "/a.csv", "--mesh", out + "/no/such/folder/a.ply"},
         "folder '" + out + "/no/such/folder' does not exist"},
        {{"--cells", out + "/a.csv", "--mesh", out}, "it is a folder"},
        {{"--mesh", out + "/same.ply", "--cloud", out + "/same.ply"},
         "--mesh and --cloud name the same file"},
        {{"--mesh", out + "/a.ply", "--mesh", out + "/b.ply"}, "option '--mesh' is given twice"},
    };
    for (const auto& c : cases) {
      const CliRun run = runPvgrid(QStringList{"export", map} + c.args);
      QCOMPARE(run.exit_status, QProcess::NormalExit);
      QVERIFY2(run.exit_code == 1, qPrintable(c.args.join(' ')));
      QVERIFY2(run.err.startsWith("pvgrid: error: ") && run.err.contains(c.message),
               qPrintable(c.args.join(' ') + " -> " + run.err));
    }
    QCOMPARE(QDir(out).entryList(QDir::Files), QStringList());
  }
  void aFailedExportLeavesAnEarlierFileAsItWas() {
    // --cells is first in line, the mesh's folder is missing: the old CSV must stay as it was.
    const QString out = dir_ + "/keep";
    QDir().mkpath(out);
    const QString csv = out + "/cells.csv";
    {
      QFile file(csv);
      QVERIFY(file.open(QIODevice::WriteOnly));
      file.write("x,y,z,p\n1,2,3,0.5\n");
    }
    const CliRun run = runPvgrid({"export", QString::fromStdString(pvg_), "--cells", csv, "--mesh",
                                  out + "/missing/mesh.ply"});
    QCOMPARE(run.exit_code, 1);
    QVERIFY(run.out.isEmpty());
    QCOMPARE(readAll(csv.toStdString()), std::string("x,y,z,p\n1,2,3,0.5\n"));
  }
  void renderRefusesViewsThatWouldBeEmpty() {
    const QString map = QString::fromStdString(pvg_);
    const struct {
      QStringList args;
      QString message;
    } cases[] = {
        {{"--view", "iso", "--iso", "0.99"}, "--iso 0.99: the iso-surface is empty"},
        {{"--view", "slice", "--slice", "100,100,100:0,0,1"}, "misses the map, whose bounds are"},
        {{"--slice", "1,2,3:0,0,1,"}, "--slice normal: expected a comma-separated list"},
        {{"--resolution", "0.5"}, "--resolution applies to datasets"},
        {{"--size", "64x64", "--size", "80x80"}, "option '--size' is given twice"},
        // A threshold, a height cut or a slice with the voxels that leave nothing to draw.
        {{"--view", "voxels", "--threshold", "0.999:1"},
         "the voxels view is empty: no cell with p in [0.999, 1.00]; the map's observed p lie in"},
        {{"--view", "voxels", "--clip-z", "-100"},
         "no cell with p in (0.50, 1.00] at or below z = -100.00 m (--clip-z)"},
        {{"--view", "voxels", "--slice", "1e9,0,0:1,0,0"}, "misses the map, whose bounds are"},
    };
    for (const auto& c : cases) {
      const CliRun run =
          runPvgrid(QStringList{"render", map, "--out", dir_ + "/empty.png"} + c.args);
      QVERIFY2(run.exit_code == 1, qPrintable(c.args.join(' ')));
      QVERIFY2(run.err.startsWith("pvgrid: error: ") && run.err.contains(c.message),
               qPrintable(c.args.join(' ') + " -> " + run.err));
    }
    QVERIFY(!QFile::exists(dir_ + "/empty.png"));
    // A cloud cut below all its hits.
    const CliRun cut = runPvgrid(
        {"render",
         QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room/stop_00.csv")),
         "--clip-z", "-100", "--out", dir_ + "/empty.png"});
    QCOMPARE(cut.exit_code, 1);
    QVERIFY2(
        cut.err.contains("the cloud view is empty: no hit in 1 stop at or below z = -100.00 m"),
        qPrintable(cut.err));
    QVERIFY(!QFile::exists(dir_ + "/empty.png"));
    // The keyword export takes selects the same cells in render.
    const CliRun occupied = runPvgrid(
        {"render", map, "--threshold", "occupied", "--size", "64x48", "--out", dir_ + "/o.png"});
    QVERIFY2(occupied.exit_code == 0, qPrintable(occupied.err));
    // --steps names a folder: an image name there is a mistake.
    const CliRun steps = runPvgrid(
        {"render", QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room")),
         "--steps", "--out", dir_ + "/steps.png"});
    QCOMPARE(steps.exit_code, 1);
    QVERIFY2(steps.err.contains("looks like an image file"), qPrintable(steps.err));
    QVERIFY(!QFileInfo::exists(dir_ + "/steps.png"));
  }
  void renderRefusesAnOutputThatIsNotAPngAndKeepsTheFile() {
    const QString map = QString::fromStdString(pvg_);
    const QString victim = dir_ + "/victim.pvg";
    QFile::remove(victim);
    QVERIFY(QFile::copy(map, victim));
    const std::string before = readAll(victim.toStdString());
    // Rendering a map onto itself (a PNG under a .pvg name) would have destroyed the map.
    const CliRun onto_map = runPvgrid({"render", victim, "--out", victim, "--size", "64x64"});
    QCOMPARE(onto_map.exit_code, 1);
    QVERIFY2(onto_map.err.contains("expected an image name ending in .png"),
             qPrintable(onto_map.err));
    QVERIFY(readAll(victim.toStdString()) == before);
    // --steps into a path held by a file: a clear error, not an internal one.
    const CliRun steps = runPvgrid({"render", map, "--steps", "--out", victim});
    QCOMPARE(steps.exit_code, 1);
    QVERIFY2(steps.err.startsWith("pvgrid: error: ") && steps.err.contains("expected a folder"),
             qPrintable(steps.err));
    QVERIFY(readAll(victim.toStdString()) == before);
  }
  void renderStepsWritesAllImagesOrNone() {
    // A folder in the way of one step's image: refused before any image is written, and the
    // images of an earlier run stay as they were.
    const QString data = QString::fromStdString(pvgrid::test::sourcePath("sample_data/box-room"));
    const QString folder = dir_ + "/steps-all-or-none";
    QDir(folder).removeRecursively();
    QVERIFY(QDir().mkpath(folder + "/step_001.png"));
    {
      QFile earlier(folder + "/step_000.png");
      QVERIFY(earlier.open(QIODevice::WriteOnly));
      earlier.write("an earlier image");
    }
    const CliRun run = runPvgrid({"render", data, "--steps", "--stop", "2", "--resolution", "0.2",
                                  "--size", "64x48", "--out", folder});
    QCOMPARE(run.exit_code, 1);
    QVERIFY2(run.err.contains("step_001.png': it is a folder"), qPrintable(run.err));
    QCOMPARE(readAll((folder + "/step_000.png").toStdString()), std::string("an earlier image"));
    QVERIFY(!QFileInfo::exists(folder + "/step_002.png"));
    QCOMPARE(QDir(folder).entryList(QDir::Files | QDir::NoDotAndDotDot).size(), 1);
  }
};

QTEST_APPLESS_MAIN(TestExportCommand)
#include "TestExportCommand.moc"
