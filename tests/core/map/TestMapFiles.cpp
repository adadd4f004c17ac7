#include <QtTest>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "MapFileTestSupport.h"
#include "MapTestMain.h"
#include "TestData.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/ThreeDtk.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/sweep/Cloud.h"

using namespace pvgrid;
namespace fs = std::filesystem;

namespace {

using namespace pvgrid::test::mapfiles;

/// The grid's blocks with observed cells in the documented file order: increasing key, x first.
std::vector<const Block*> blocksInKeyOrder(const VoxelGrid& grid) {
  std::vector<const Block*> order;
  for (const Block& block : grid.blocks()) {
    if (block.observedCount() > 0)
      order.push_back(&block);
  }
  std::sort(order.begin(), order.end(), [](const Block* a, const Block* b) {
    return std::make_tuple(a->key().x, a->key().y, a->key().z) <
           std::make_tuple(b->key().x, b->key().y, b->key().z);
  });
  return order;
}

/// Empty when equal, else the first difference.
std::string gridDifference(const VoxelGrid& a, const VoxelGrid& b) {
  const OccupancyOptions& x = a.options();
  const OccupancyOptions& y = b.options();
  if (x.resolution != y.resolution || x.mode != y.mode || x.prob_hit != y.prob_hit ||
      x.prob_miss != y.prob_miss || x.clamp_min != y.clamp_min || x.clamp_max != y.clamp_max ||
      x.occupancy_threshold != y.occupancy_threshold || x.tau != y.tau ||
      x.max_range != y.max_range || x.no_return_free_length != y.no_return_free_length ||
      x.sigma_pose != y.sigma_pose || x.spread_sigmas != y.spread_sigmas ||
      x.free_stop_sigmas != y.free_stop_sigmas)
    return "options differ";
  if (a.sweepCount() != b.sweepCount())
    return "sweep counts differ";
  if (a.blockCount() != b.blockCount())
    return "block counts differ";
  for (std::size_t i = 0; i < a.blocks().size(); ++i) {
    const Block& p = a.blocks()[i];
    const Block* found = b.findBlock(p.key());  // a file holds the blocks in key order
    if (found == nullptr)
      return "block " + std::to_string(i) + " is missing";
    const Block& q = *found;
    if (std::memcmp(p.observed().words, q.observed().words, sizeof p.observed().words) != 0)
      return "block " + std::to_string(i) + " has another observed mask";
    float pv[kBlockCells];
    float qv[kBlockCells];
    p.copyValues(pv);
    q.copyValues(qv);
    if (std::memcmp(pv, qv, sizeof(float) * p.observedCount()) != 0)
      return "block " + std::to_string(i) + " has other log-odds bits";
  }
  return {};
}

/// An independent CRC-32 (bitwise, zlib's), to check the documented trailer.
std::uint32_t crc32Of(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

/// Recomputes the trailing CRC-32 of a .pvg image after editing it.
void fixChecksum(Bytes& bytes) {
  const std::uint32_t crc = crc32Of(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i)
    bytes[bytes.size() - 4 + i] = static_cast<unsigned char>(crc >> (8 * i));
}

/// The message of the ParseError loadMap throws for `path` (empty if none or another error).
QString loadError(const std::string& path) {
  try {
    loadMap(path);
  } catch (const ParseError& e) {
    return QString::fromStdString(e.what());
  } catch (const std::exception& e) {
    return "not a ParseError: " + QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

class TestMapFiles : public QObject {
  Q_OBJECT
 private slots:
  void pvgRoundTripIsBitExact() {
    const VoxelGrid grid = syntheticGrid();
    QVERIFY(grid.counts().occupied > 100);
    QVERIFY(grid.counts().free > 1000);
    const std::string path = tempDir("pvg-roundtrip") + "/map.pvg";
    saveMap(grid, path);
    const VoxelGrid loaded = loadMap(path);
    QCOMPARE(QString::fromStdString(gridDifference(grid, loaded)), QString());
    QCOMPARE(loaded.sweepCount(), 3);
    std::size_t cells = 0;
    grid.forEachCell([&](const VoxelKey& k, float l) {
      const CellView c = loaded.cell(k);
      QVERIFY(c.observed);
      QVERIFY(std::memcmp(&c.log_odds, &l, sizeof l) == 0);
      ++cells;
    });
    QCOMPARE(loaded.counts().observed(), cells);
  }
  void pvgKeepsRelaxedModeAndEveryOption() {
    OccupancyOptions o;
    o.resolution = 0.08;
    o.mode = OccupancyMode::Relaxed;
    o.prob_hit = 0.8;
    o.prob_miss = 0.35;
    o.clamp_min = 0.05;
    o.clamp_max = 0.99;
    o.occupancy_threshold = 0.6;
    o.tau = 1.5;
    o.max_range = 2.6;
    o.no_return_free_length = 1.25;
    o.sigma_pose = 0.02;
    o.spread_sigmas = 2.5;
    o.free_stop_sigmas = 1.5;
    const VoxelGrid grid = syntheticGrid(o);
    const std::string path = tempDir("pvg-relaxed") + "/relaxed.pvg";
    saveMap(grid, path);
    QCOMPARE(QString::fromStdString(gridDifference(grid, loadMap(path))), QString());
  }
  void pvgOfEmptyGridIsHeaderAndChecksum() {
    const std::string path = tempDir("pvg-empty") + "/empty.pvg";
    saveMap(VoxelGrid(), path);
    const Bytes bytes = readBytes(path);
    QCOMPARE(bytes.size(), std::size_t(140));
    QCOMPARE(std::string(reinterpret_cast<const char*>(bytes.data()), 8),
             std::string("PVGRID\0\0", 8));
    QCOMPARE(loadMap(path).blockCount(), std::size_t(0));
  }
  void pvgLayoutIsAsDocumented() {
    const VoxelGrid grid = syntheticGrid();
    const std::string path = tempDir("pvg-layout") + "/map.pvg";
    saveMap(grid, path);
    const Bytes b = readBytes(path);
    auto u64 = [&](std::size_t at) {
      std::uint64_t v = 0;
      for (int i = 0; i < 8; ++i)
        v |= std::uint64_t(b[at + i]) << (8 * i);
      return v;
    };
    QCOMPARE(b[8], static_cast<unsigned char>(1));  // version 1, little-endian
    double resolution;
    const std::uint64_t bits = u64(16);
    std::memcpy(&resolution, &bits, 8);
    QCOMPARE(resolution, 0.05);
    QCOMPARE(u64(112), std::uint64_t(3));                  // sweeps
    QCOMPARE(u64(120), std::uint64_t(grid.blockCount()));  // blocks
    QCOMPARE(u64(128), std::uint64_t(b.size()));           // file bytes
    std::uint64_t expected = 140;
    for (const Block& block : grid.blocks())
      expected += 76 + 4 * std::uint64_t(block.observedCount());
    QCOMPARE(std::uint64_t(b.size()), expected);
    // The blocks follow in increasing key order (x, then y, then z).
    std::size_t at = 136;
    for (const Block* block : blocksInKeyOrder(grid)) {
      std::int32_t key[3];
      std::memcpy(key, &b[at], 12);
      QCOMPARE(key[0], block->key().x);
      QCOMPARE(key[1], block->key().y);
      QCOMPARE(key[2], block->key().z);
      at += 76 + 4 * std::size_t(block->observedCount());
    }
    std::uint32_t stored = 0;
    for (int i = 0; i < 4; ++i)
      stored |= std::uint32_t(b[b.size() - 4 + i]) << (8 * i);
    QCOMPARE(stored, crc32Of(b.data(), b.size() - 4));
    QCOMPARE(crc32Of(reinterpret_cast<const unsigned char*>("123456789"), 9), 0xCBF43926u);
  }
  void oneMapGivesOneFileWhateverTheThreadCount() {
    // Threads create blocks in an order of their own (so does the scalar ray casting against
    // the four-lane one); the file does not depend on it.
    const std::string scan = test::realDataPath("3dtk-nodding-laser/scan000.3d");
    if (scan.empty() || !fs::exists(scan))
      QSKIP("real data not available");
    const Cloud cloud = readThreeDtkScan(scan, threeDtkSensor());
    std::vector<Bytes> files;
    std::vector<std::vector<BlockKey>> orders;
    for (const int threads : {1, 2}) {
      OccupancyOptions options;
      options.threads = threads;
      VoxelGrid grid(options);
      grid.integrate(cloud, 0);
      std::vector<BlockKey> order;
      for (const Block& block : grid.blocks())
        order.push_back(block.key());
      orders.push_back(order);
      const std::string path = tempDir("pvg-threads") + "/map" + std::to_string(threads) + ".pvg";
      saveMap(grid, path);
      files.push_back(readBytes(path));
    }
    QCOMPARE(orders[0].size(), orders[1].size());
    std::size_t first_difference = 0;
    while (first_difference < orders[0].size() &&
           orders[0][first_difference] == orders[1][first_difference])
      ++first_difference;
    qInfo("%zu blocks; the allocation orders of 1 and 2 threads first differ at block %zu",
          orders[0].size(), first_difference);
    QVERIFY2(first_difference < orders[0].size(), "the grids allocate in the same order: no test");
    QVERIFY(files[0] == files[1]);
  }

  void pvgRoundTripOfRealScanIsBitExact() {
    const std::string scan = test::realDataPath("3dtk-nodding-laser/scan000.3d");
    if (scan.empty() || !fs::exists(scan))
      QSKIP("real data not available");
    const Cloud cloud = readThreeDtkScan(scan, threeDtkSensor());
    VoxelGrid grid;
    grid.integrate(cloud, 0);
    const std::string path = tempDir("pvg-real") + "/scan000.pvg";
    QElapsedTimer timer;
    timer.start();
    saveMap(grid, path);
    const qint64 save_ms = timer.restart();
    const VoxelGrid loaded = loadMap(path);
    const qint64 load_ms = timer.elapsed();
    qInfo(
        "real scan: %zu blocks, %zu cells, %.1f MB file, %.1f MB grid, save %lld ms, load %lld ms",
        grid.blockCount(), grid.counts().observed(), fs::file_size(path) / 1e6,
        grid.memoryBytes() / 1e6, static_cast<long long>(save_ms), static_cast<long long>(load_ms));
    QCOMPARE(QString::fromStdString(gridDifference(grid, loaded)), QString());
#ifdef PVGRID_HAVE_OCTOMAP
    timer.restart();
    writeOctomapOt(grid, path + ".ot");
    const qint64 ot_write_ms = timer.restart();
    const VoxelGrid from_ot = readOctomap(path + ".ot");
    const qint64 ot_read_ms = timer.restart();
    writeOctomapBt(grid, path + ".bt");
    const qint64 bt_write_ms = timer.restart();
    const VoxelGrid from_bt = readOctomap(path + ".bt");
    const qint64 bt_read_ms = timer.elapsed();
    qInfo(
        "real scan: .ot %.1f MB write %lld ms read %lld ms; .bt %.2f MB write %lld ms read %lld ms",
        fs::file_size(path + ".ot") / 1e6, static_cast<long long>(ot_write_ms),
        static_cast<long long>(ot_read_ms), fs::file_size(path + ".bt") / 1e6,
        static_cast<long long>(bt_write_ms), static_cast<long long>(bt_read_ms));
    QCOMPARE(from_ot.counts().observed(), grid.counts().observed());
    QVERIFY(cellsInState(from_ot, CellState::Occupied) == cellsInState(grid, CellState::Occupied));
    QVERIFY(cellsInState(from_bt, CellState::Occupied) == cellsInState(grid, CellState::Occupied));
    QVERIFY(cellsInState(from_bt, CellState::Free) == cellsInState(grid, CellState::Free));
#endif
  }

  void flippedByteIsReportedAsChecksumMismatch() {
    const std::string dir = tempDir("pvg-flip");
    saveMap(syntheticGrid(), dir + "/map.pvg");
    Bytes b = readBytes(dir + "/map.pvg");
    b[b.size() / 2] ^= 0x10;
    writeBytes(dir + "/flipped.pvg", b);
    const QString message = loadError(dir + "/flipped.pvg");
    QVERIFY2(message.contains("damaged: checksum mismatch"), qPrintable(message));
    QVERIFY2(message.contains("flipped.pvg"), qPrintable(message));
  }
  void truncatedFileNamesByteAndBlock() {
    const std::string dir = tempDir("pvg-truncated");
    const VoxelGrid grid = syntheticGrid();
    saveMap(grid, dir + "/map.pvg");
    Bytes b = readBytes(dir + "/map.pvg");
    // Cut inside the values of a block after the first one holding at least 4 values: the
    // blocks before it + its fixed part + 3 values.
    const std::vector<const Block*> in_file = blocksInKeyOrder(grid);
    std::size_t index = 1;
    std::size_t at = 136 + 76 + 4 * std::size_t(in_file[0]->observedCount());
    while (in_file[index]->observedCount() < 4) {
      at += 76 + 4 * std::size_t(in_file[index]->observedCount());
      ++index;
    }
    const std::size_t cut = at + 76 + 12;
    const std::size_t missing = 4 * std::size_t(in_file[index]->observedCount()) - 12;
    b.resize(cut);
    writeBytes(dir + "/cut.pvg", b);
    const QString message = loadError(dir + "/cut.pvg");
    const QString expected = QString("expected %1 more bytes of block %2 of %3")
                                 .arg(missing)
                                 .arg(index + 1)
                                 .arg(grid.blockCount());
    QVERIFY2(message.contains(expected), qPrintable(message));
    QVERIFY2(message.contains(QString("truncated at byte %1").arg(cut)), qPrintable(message));
    b.resize(100);
    writeBytes(dir + "/header.pvg", b);
    QVERIFY(loadError(dir + "/header.pvg").contains("36 more bytes of the header"));
  }
  void wrongMagicIsNotAPvgridMap() {
    const std::string path = tempDir("pvg-magic") + "/text.pvg";
    writeBytes(path, Bytes{'G', 'I', 'F', '8', '9', 'a', 0, 1, 2, 3, 4, 5});
    const QString message = loadError(path);
    QVERIFY2(
        message.contains("expected magic PVGRID, found \"GIF89a\\x00\\x01\": not a pvgrid map"),
        qPrintable(message));
  }
  void futureVersionIsRefused() {
    const std::string path = tempDir("pvg-version") + "/future.pvg";
    saveMap(syntheticGrid(), path);
    Bytes b = readBytes(path);
    b[8] = 2;
    writeBytes(path, b);
    const QString message = loadError(path);
    QVERIFY2(message.contains("unsupported .pvg version 2, this pvgrid reads 1"),
             qPrintable(message));
  }
  void emptyFileIsRefused() {
    const std::string path = tempDir("pvg-emptyfile") + "/empty.pvg";
    writeBytes(path, {});
    const QString message = loadError(path);
    QVERIFY2(message.contains("an empty file: not a pvgrid map"), qPrintable(message));
    QVERIFY(loadError(tempDir("pvg-missing") + "/none.pvg").contains("no such file"));
  }
  void absurdCountsWithValidChecksumAreRefused() {
    const std::string path = tempDir("pvg-counts") + "/counts.pvg";
    saveMap(syntheticGrid(), path);
    Bytes b = readBytes(path);
    for (int i = 0; i < 8; ++i)
      b[120 + i] = 0xFF;  // 2^64 - 1 blocks
    fixChecksum(b);
    writeBytes(path, b);
    QVERIFY(loadError(path).contains("a block count that fits"));
    b = readBytes(path);
    b[16 + 7] = 0x7F;  // resolution becomes huge
    b[120 + 7] = 0;
    fixChecksum(b);
    writeBytes(path, b);
    QVERIFY(!loadError(path).isEmpty());
  }
  void randomDamageNeverCrashes() {
    const std::string dir = tempDir("pvg-fuzz");
    VoxelGrid small;
    small.integrate(syntheticCloud({0, 0, 0}, 60, 9), 0);
    saveMap(small, dir + "/small.pvg");
    const Bytes original = readBytes(dir + "/small.pvg");
    std::mt19937 rng(42);
    int refused = 0;
    for (int round = 0; round < 300; ++round) {
      Bytes b = original;
      const int flips = 1 + int(rng() % 4);
      for (int f = 0; f < flips; ++f)
        b[rng() % b.size()] ^= static_cast<unsigned char>(1u << (rng() % 8));
      if (round % 3 == 0)
        b.resize(rng() % b.size());
      else if (round % 3 == 1 && b.size() >= 8)
        fixChecksum(b);  // reach the structural checks
      writeBytes(dir + "/fuzz.pvg", b);
      refused += loadError(dir + "/fuzz.pvg").isEmpty() ? 0 : 1;
    }
    QVERIFY(refused > 200);
  }
  void failedSaveLeavesOldMap() {
    const std::string dir = tempDir("pvg-failed-save");
    const std::string path = dir + "/map.pvg";
    VoxelGrid old_grid;
    old_grid.integrate(syntheticCloud({0, 0, 0}, 50, 5), 0);
    saveMap(old_grid, path);
    const Bytes before = readBytes(path);
    const VoxelGrid bigger = syntheticGrid();
    // The file size limit makes the write fail as a full disk would (even for root).
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit limited = saved;
    limited.rlim_cur = before.size() + 100;
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &limited);
    bool failed = false;
    try {
      saveMap(bigger, path);
    } catch (const FileError&) {
      failed = true;
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, old_handler);
    QVERIFY(failed);
    QVERIFY(readBytes(path) == before);
    QCOMPARE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1L);
    // A target that is a folder.
    fs::create_directory(dir + "/folder.pvg");
    QVERIFY_EXCEPTION_THROWN(saveMap(bigger, dir + "/folder.pvg"), FileError);
    QVERIFY(fs::is_directory(dir + "/folder.pvg"));
    // A read-only folder (root writes anyway, so only checked for other users).
    if (::geteuid() != 0) {
      fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
      QVERIFY_EXCEPTION_THROWN(saveMap(bigger, path), FileError);
      fs::permissions(dir, fs::perms::owner_all);
      QVERIFY(readBytes(path) == before);
    }
    QCOMPARE(QString::fromStdString(gridDifference(old_grid, loadMap(path))), QString());
  }
};

PVGRID_MAP_SUITE(TestMapFiles);
#include "TestMapFiles.moc"
