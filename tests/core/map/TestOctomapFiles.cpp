// OctoMap interop of the map files: .bt written by pvgrid read by liboctomap and its tools,
// .bt / .ot read back, pruned leaves, damaged files, keys beyond OctoMap's range; without
// OctoMap, the functions say so.

#include <QtTest>

#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#ifdef PVGRID_HAVE_OCTOMAP
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#endif

#include "MapFileTestSupport.h"
#include "MapTestMain.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"
#include "pvgrid/map/VoxelGrid.h"

using namespace pvgrid;
using namespace pvgrid::test::mapfiles;

namespace {

#ifdef PVGRID_HAVE_OCTOMAP
/// Occupied and free cells of an OctoMap tree at full depth (pruned leaves expanded), as pvgrid
/// keys.
void octomapCells(const octomap::OcTree& tree, KeySet& occupied, KeySet& free) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const int edge = 1 << (16 - int(it.getDepth()));
    const octomap::OcTreeKey k = it.getKey();
    KeySet& target = tree.isNodeOccupied(*it) ? occupied : free;
    for (int z = 0; z < edge; ++z)
      for (int y = 0; y < edge; ++y)
        for (int x = 0; x < edge; ++x)
          target.insert({k[0] - edge / 2 - 32768 + x, k[1] - edge / 2 - 32768 + y,
                         k[2] - edge / 2 - 32768 + z});
  }
}

QString octomapError(const std::string& path, const OctomapReadOptions& options = {}) {
  try {
    readOctomap(path, options);
  } catch (const ParseError& e) {
    return QString::fromStdString(e.what());
  } catch (const std::exception& e) {
    return "not a ParseError: " + QString::fromStdString(e.what());
  }
  return {};
}
#endif

}  // namespace

class TestOctomapFiles : public QObject {
  Q_OBJECT
 private slots:
#ifdef PVGRID_HAVE_OCTOMAP
  void btWrittenByPvgridIsReadByLiboctomap() {
    const VoxelGrid grid = syntheticGrid();
    const std::string path = tempDir("bt-liboctomap") + "/map.bt";
    writeOctomapBt(grid, path);
    octomap::OcTree tree(0.1);
    QVERIFY(tree.readBinary(path));
    QCOMPARE(tree.getResolution(), 0.05);
    KeySet occupied;
    KeySet free;
    octomapCells(tree, occupied, free);
    QVERIFY(occupied == cellsInState(grid, CellState::Occupied));
    QVERIFY(free == cellsInState(grid, CellState::Free));
    // Same keys as OctoMap's own coordToKey for the cell centres.
    grid.forEachCell([&](const VoxelKey& k, float) {
      const Eigen::Vector3d c = grid.centerOf(k);
      const octomap::OcTreeKey ok = tree.coordToKey(c.x(), c.y(), c.z());
      QCOMPARE(int(ok[0]) - 32768, k.x);
      QCOMPARE(int(ok[2]) - 32768, k.z);
    });
  }
  void btIsByteForByteWhatLiboctomapWritesForTheSameTree() {
    // pvgrid writes the header itself (liboctomap's writer prints " done." to stderr); the file
    // must still be exactly what OcTree::writeBinary makes of the tree it holds.
    const VoxelGrid grid = syntheticGrid();
    const std::string path = tempDir("bt-bytes") + "/map.bt";
    writeOctomapBt(grid, path);
    std::ifstream file(path, std::ios::binary);
    const std::string ours((std::istreambuf_iterator<char>(file)),
                           std::istreambuf_iterator<char>());
    octomap::OcTree tree(0.1);
    QVERIFY(tree.readBinary(path));
    std::ostringstream theirs(std::ios::out | std::ios::binary);
    QVERIFY(tree.writeBinary(theirs));
    QCOMPARE(ours.size(), theirs.str().size());
    QVERIFY(ours == theirs.str());
    QVERIFY(ours.rfind("# Octomap OcTree binary file\n", 0) == 0);
  }
  void btReadBackByPvgridHasSameCells() {
    const VoxelGrid grid = syntheticGrid();
    const std::string path = tempDir("bt-pvgrid") + "/map.bt";
    writeOctomapBt(grid, path);
    const VoxelGrid back = readOctomap(path);
    QCOMPARE(back.resolution(), 0.05);
    QVERIFY(cellsInState(back, CellState::Occupied) == cellsInState(grid, CellState::Occupied));
    QVERIFY(cellsInState(back, CellState::Free) == cellsInState(grid, CellState::Free));
    QCOMPARE(back.cell(*cellsInState(grid, CellState::Occupied).begin()).log_odds,
             logOddsOf(0.971));
  }
  void otRoundTripKeepsLogOdds() {
    const VoxelGrid grid = syntheticGrid();
    const std::string path = tempDir("ot") + "/map.ot";
    writeOctomapOt(grid, path);
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(path));
    auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
    QVERIFY(tree != nullptr);
    const VoxelGrid back = readOctomap(path);
    QCOMPARE(back.counts().observed(), grid.counts().observed());
    grid.forEachCell([&](const VoxelKey& k, float l) {
      const octomap::OcTreeNode* node =
          tree->search(octomap::OcTreeKey(k.x + 32768, k.y + 32768, k.z + 32768));
      QVERIFY(node != nullptr);
      QCOMPARE(node->getLogOdds(), l);
      const CellView c = back.cell(k);
      QVERIFY(c.observed && std::memcmp(&c.log_odds, &l, sizeof l) == 0);
    });
  }
  void prunedOctomapLeavesExpandToCells() {
    octomap::OcTree tree(0.1);
    for (int z = 0; z < 16; ++z)
      for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
          tree.updateNode(octomap::OcTreeKey(32768 + x, 32768 + y, 32768 + z), false);
    tree.updateNode(octomap::OcTreeKey(32768 + 20, 32768, 32768), true);
    const std::string dir = tempDir("bt-pruned");
    QVERIFY(tree.writeBinary(dir + "/pruned.bt"));
    QVERIFY(tree.getNumLeafNodes() < 10);  // the free cube is one pruned leaf
    const VoxelGrid grid = readOctomap(dir + "/pruned.bt");
    QCOMPARE(grid.counts().free, std::size_t(4096));
    QCOMPARE(grid.counts().occupied, std::size_t(1));
    QCOMPARE(grid.state(VoxelKey{20, 0, 0}), CellState::Occupied);
    QCOMPARE(grid.state(VoxelKey{15, 15, 15}), CellState::Free);
    QCOMPARE(grid.state(VoxelKey{16, 0, 0}), CellState::Unknown);
    OctomapReadOptions limit;
    limit.max_cells = 1000;
    QVERIFY(octomapError(dir + "/pruned.bt", limit).contains("OctomapReadOptions::max_cells"));
  }
  void octomapToolsReadPvgridFiles() {
    const QString convert = QStandardPaths::findExecutable("convert_octree");
    if (convert.isEmpty())
      QSKIP("convert_octree (Debian package octomap-tools) is not installed");
    const VoxelGrid grid = syntheticGrid();
    const std::string dir = tempDir("octomap-tools");
    writeOctomapBt(grid, dir + "/pvgrid.bt");
    QProcess process;
    process.start(convert, {QString::fromStdString(dir + "/pvgrid.bt"),
                            QString::fromStdString(dir + "/converted.ot")});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 0);
    const VoxelGrid converted = readOctomap(dir + "/converted.ot");
    QVERIFY(cellsInState(converted, CellState::Occupied) ==
            cellsInState(grid, CellState::Occupied));
    QVERIFY(cellsInState(converted, CellState::Free) == cellsInState(grid, CellState::Free));
  }
  void damagedOctomapFilesAreRefused() {
    const std::string dir = tempDir("octomap-damaged");
    writeBytes(dir + "/text.bt", Bytes{'h', 'e', 'l', 'l', 'o', '\n'});
    QVERIFY2(octomapError(dir + "/text.bt")
                 .contains("expected '# Octomap OcTree file' header (or '# Octomap OcTree "
                           "binary file'), found 'hello': not an OctoMap file"),
             qPrintable(octomapError(dir + "/text.bt")));
    saveMap(syntheticGrid(), dir + "/map.pvg");
    QVERIFY(octomapError(dir + "/map.pvg").contains("not an OctoMap file"));
    VoxelGrid small;
    small.integrate(syntheticCloud({0, 0, 0}, 60, 11), 0);
    writeOctomapBt(small, dir + "/map.bt");
    writeOctomapOt(small, dir + "/map.ot");
    std::mt19937 rng(7);
    for (const char* name : {"/map.bt", "/map.ot"}) {
      const Bytes original = readBytes(dir + name);
      Bytes cut(original.begin(), original.begin() + original.size() / 2);
      writeBytes(dir + "/cut", cut);
      QVERIFY2(octomapError(dir + "/cut").contains("truncated at byte"),
               qPrintable(octomapError(dir + "/cut")));
      for (int round = 0; round < 100; ++round) {
        Bytes b = original;
        const std::size_t from = 60;  // keep the header, damage the nodes
        for (int f = 0; f < 3; ++f)
          b[from + rng() % (b.size() - from)] ^= static_cast<unsigned char>(1u << (rng() % 8));
        if (round % 2 == 0)
          b.resize(from + rng() % (b.size() - from));
        writeBytes(dir + "/fuzz", b);
        octomapError(dir + "/fuzz");  // refused or read, never a crash
      }
    }
  }
  void cellsBeyondOctomapRangeAreRefused() {
    VoxelGrid grid;
    grid.setLogOdds({40000, 0, 0}, 1.0f);
    QVERIFY_EXCEPTION_THROWN(writeOctomapBt(grid, tempDir("octomap-range") + "/far.bt"),
                             InvalidArgument);
  }
#else
  void octomapFunctionsSayOctomapIsMissing() {
    QVERIFY(!octomapSupported());
    try {
      readOctomap("x.bt");
      QFAIL("no error");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("built without OctoMap"));
    }
  }
#endif
};

PVGRID_MAP_SUITE(TestOctomapFiles);
#include "TestOctomapFiles.moc"
