/// \file PvgFileReader.cpp
/// loadMap: reads the whole file, checks magic, version, size, CRC-32 and every count against
/// the bytes present before building the grid.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "GridRestore.h"
#include "PvgFileFormat.h"
#include "pvgrid/Error.h"
#include "pvgrid/map/MapFile.h"

namespace pvgrid {
namespace {

namespace off = detail::pvg_offset;

/// Largest |block index| whose cells stay within the grid's index range.
constexpr std::int64_t kMaxBlockIndex = (std::int64_t(1) << 27) - 1;

std::vector<unsigned char> readWholeFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileError(path, "read", "it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw FileError(path, "open",
                    std::filesystem::exists(path, ec) ? "permission denied?" : "no such file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0)
    throw FileError(path, "read", "cannot determine its size");
  in.seekg(0, std::ios::beg);
  std::vector<unsigned char> data(static_cast<std::size_t>(size));
  if (size > 0)
    in.read(reinterpret_cast<char*>(data.data()), size);
  if (!in)
    throw FileError(path, "read", "reading failed");
  return data;
}

/// Up to 8 leading bytes, printable ones as they are, others as \xNN.
std::string quotedPrefix(const std::vector<unsigned char>& data) {
  std::string s = "\"";
  for (std::size_t i = 0; i < data.size() && i < 8; ++i) {
    const unsigned char c = data[i];
    if (c >= 0x20 && c < 0x7F && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", static_cast<unsigned>(c));
      s += hex;
    }
  }
  return s + "\"";
}

std::string hex32(std::uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", static_cast<unsigned>(v));
  return text;
}

class PvgParser {
 public:
  PvgParser(const std::string& path, std::vector<unsigned char> data)
      : path_(path), data_(std::move(data)) {}

  VoxelGrid parse() {
    checkMagicAndVersion();
    if (data_.size() < detail::kPvgHeaderBytes)
      truncated(detail::kPvgHeaderBytes - data_.size(), "the header");
    checkSizeAndChecksum();
    VoxelGrid grid(readOptions());
    readBlocks(grid);
    const std::uint64_t sweeps = getU64(off::kSweepCount);
    if (sweeps > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      fail("a sweep count up to 2^31 - 1", std::to_string(sweeps));
    detail::restoreSweepCount(grid, static_cast<int>(sweeps));
    return grid;
  }

 private:
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const {
    throw ParseError(path_, 0, 0, expected, found);
  }
  [[noreturn]] void truncated(std::uint64_t missing, const std::string& what) const {
    fail(std::to_string(missing) + " more bytes of " + what,
         "the end of the file: truncated at byte " + std::to_string(data_.size()));
  }
  std::uint64_t getU64(std::size_t at) const { return detail::getU64(data_.data() + at); }
  double getF64(std::size_t at) const { return detail::getF64(data_.data() + at); }

  void checkMagicAndVersion() const {
    if (data_.empty())
      fail("magic PVGRID", "an empty file: not a pvgrid map");
    const std::size_t n = std::min<std::size_t>(data_.size(), sizeof detail::kPvgMagic);
    if (std::memcmp(data_.data(), detail::kPvgMagic, n) != 0)
      fail("magic PVGRID", quotedPrefix(data_) + ": not a pvgrid map");
    if (data_.size() < off::kVersion + 4)
      truncated(off::kVersion + 4 - data_.size(), "the header");
    const std::uint32_t version = detail::getU32(data_.data() + off::kVersion);
    if (version != kPvgFormatVersion) {
      fail("format version " + std::to_string(kPvgFormatVersion),
           std::to_string(version) + ": unsupported .pvg version " + std::to_string(version) +
               ", this pvgrid reads " + std::to_string(kPvgFormatVersion));
    }
  }

  /// Total size from the header against the bytes present; then the CRC-32.
  void checkSizeAndChecksum() const {
    const std::uint64_t declared = getU64(off::kFileBytes);
    const std::uint64_t actual = data_.size();
    if (actual < declared)
      locateTruncation();
    if (actual > declared) {
      fail("the end of the map at byte " + std::to_string(declared),
           std::to_string(actual - declared) + " more bytes (damaged header or appended data)");
    }
    if (declared < detail::kPvgHeaderBytes + detail::kPvgChecksumBytes)
      fail("a file size of at least 140 bytes in the header", std::to_string(declared));
    const std::size_t body = data_.size() - detail::kPvgChecksumBytes;
    detail::Crc32 crc;
    crc.update(data_.data(), body);
    const std::uint32_t stored = detail::getU32(data_.data() + body);
    if (crc.value() != stored) {
      fail("checksum " + hex32(stored), hex32(crc.value()) + ": damaged: checksum mismatch");
    }
  }

  /// Walks the blocks present to say where a short file ends; always throws.
  [[noreturn]] void locateTruncation() const {
    const std::uint64_t blocks = getU64(off::kBlockCount);
    const std::uint64_t size = data_.size();
    std::uint64_t pos = detail::kPvgHeaderBytes;
    for (std::uint64_t k = 0; k < blocks; ++k) {
      const std::string what = "block " + std::to_string(k + 1) + " of " + std::to_string(blocks);
      if (pos + detail::kPvgBlockFixedBytes > size)
        truncated(pos + detail::kPvgBlockFixedBytes - size, what + " (at least)");
      int cells = 0;
      for (int w = 0; w < kMaskWords; ++w)
        cells += __builtin_popcountll(getU64(pos + 12 + 8 * w));
      const std::uint64_t end = pos + detail::kPvgBlockFixedBytes + 4 * std::uint64_t(cells);
      if (end > size)
        truncated(end - size, what);
      pos = end;
    }
    if (pos + detail::kPvgChecksumBytes > size)
      truncated(pos + detail::kPvgChecksumBytes - size, "the checksum");
    fail("a file of " + std::to_string(getU64(off::kFileBytes)) + " bytes as the header says",
         std::to_string(size) + " bytes holding all blocks: damaged header");
  }

  OccupancyOptions readOptions() const {
    OccupancyOptions o;
    const std::uint32_t mode = detail::getU32(data_.data() + off::kMode);
    if (mode > 1)
      fail("mode 0 (crisp) or 1 (relaxed)", std::to_string(mode));
    o.mode = mode == 1 ? OccupancyMode::Relaxed : OccupancyMode::Crisp;
    o.resolution = getF64(off::kResolution);
    o.prob_hit = getF64(off::kProbHit);
    o.prob_miss = getF64(off::kProbMiss);
    o.clamp_min = getF64(off::kClampMin);
    o.clamp_max = getF64(off::kClampMax);
    o.occupancy_threshold = getF64(off::kOccupancyThreshold);
    o.tau = getF64(off::kTau);
    o.max_range = getF64(off::kMaxRange);
    o.no_return_free_length = getF64(off::kNoReturnFreeLength);
    o.sigma_pose = getF64(off::kSigmaPose);
    o.spread_sigmas = getF64(off::kSpreadSigmas);
    o.free_stop_sigmas = getF64(off::kFreeStopSigmas);
    try {
      o.validate();
    } catch (const InvalidArgument& e) {
      fail("occupancy options in range", e.what());
    }
    return o;
  }

  void readBlocks(VoxelGrid& grid) const {
    const std::uint64_t blocks = getU64(off::kBlockCount);
    const std::uint64_t end = data_.size() - detail::kPvgChecksumBytes;
    if (blocks > (end - detail::kPvgHeaderBytes) / detail::kPvgBlockFixedBytes) {
      fail("a block count that fits in " + std::to_string(data_.size()) + " bytes",
           std::to_string(blocks));
    }
    std::uint64_t pos = detail::kPvgHeaderBytes;
    float values[kBlockCells];
    for (std::uint64_t k = 0; k < blocks; ++k) {
      const std::string what = "block " + std::to_string(k + 1) + " of " + std::to_string(blocks);
      if (pos + detail::kPvgBlockFixedBytes > end)
        fail(what, "the end of the blocks at byte " + std::to_string(end));
      const unsigned char* p = data_.data() + pos;
      const BlockKey key{static_cast<std::int32_t>(detail::getU32(p)),
                         static_cast<std::int32_t>(detail::getU32(p + 4)),
                         static_cast<std::int32_t>(detail::getU32(p + 8))};
      for (int axis = 0; axis < 3; ++axis) {
        if (key[axis] < -kMaxBlockIndex - 1 || key[axis] > kMaxBlockIndex)
          fail("block indices within +-2^27 in " + what, std::to_string(key[axis]));
      }
      if (grid.findBlock(key) != nullptr)
        fail("each block once", "a second " + what + " with the same key");
      BlockMask mask;
      for (int w = 0; w < kMaskWords; ++w)
        mask.words[w] = getU64(pos + 12 + 8 * w);
      const int cells = mask.count();
      if (cells == 0)
        fail("at least one observed cell in " + what, "none");
      pos += detail::kPvgBlockFixedBytes;
      if (pos + 4 * std::uint64_t(cells) > end)
        fail(std::to_string(cells) + " values of " + what, "the end of the blocks");
      for (int i = 0; i < cells; ++i) {
        values[i] = detail::getF32(data_.data() + pos + 4 * i);
        if (!std::isfinite(values[i]))
          fail("finite log-odds in " + what, std::to_string(values[i]));
      }
      pos += 4 * std::uint64_t(cells);
      detail::restoreBlock(grid, key, mask, values);
    }
    if (pos != end) {
      fail("the checksum after the last block at byte " + std::to_string(pos),
           std::to_string(end - pos) + " more bytes");
    }
  }

  std::string path_;
  std::vector<unsigned char> data_;
};

}  // namespace

VoxelGrid loadMap(const std::string& path) {
  return PvgParser(path, readWholeFile(path)).parse();
}

}  // namespace pvgrid
