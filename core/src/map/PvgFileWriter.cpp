/// \file PvgFileWriter.cpp
/// saveMap: streams the header, the observed blocks (in key order) and the CRC-32 into
/// writeFileAtomically.

#include <algorithm>
#include <ostream>
#include <tuple>
#include <vector>

#include "PvgFileFormat.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/map/MapFile.h"

namespace pvgrid {
namespace {

/// Buffers bytes, keeps the running CRC and writes to the stream in large pieces.
class ChecksummedWriter {
 public:
  explicit ChecksummedWriter(std::ostream& out) : out_(out) { buffer_.reserve(kChunk); }
  void write(const unsigned char* data, std::size_t n) {
    crc_.update(data, n);
    buffer_.insert(buffer_.end(), data, data + n);
    if (buffer_.size() >= kChunk)
      flush();
  }
  void flush() {
    out_.write(reinterpret_cast<const char*>(buffer_.data()),
               static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }
  std::uint32_t crc() const { return crc_.value(); }

 private:
  static constexpr std::size_t kChunk = 1 << 16;
  std::ostream& out_;
  std::vector<unsigned char> buffer_;
  detail::Crc32 crc_;
};

void writeHeader(const VoxelGrid& grid, std::uint64_t blocks, std::uint64_t file_bytes,
                 ChecksummedWriter& out) {
  namespace off = detail::pvg_offset;
  const OccupancyOptions& o = grid.options();
  unsigned char h[detail::kPvgHeaderBytes] = {};
  for (int i = 0; i < 8; ++i)
    h[i] = static_cast<unsigned char>(detail::kPvgMagic[i]);
  detail::putU32(h + off::kVersion, kPvgFormatVersion);
  detail::putU32(h + off::kMode, o.mode == OccupancyMode::Relaxed ? 1u : 0u);
  detail::putF64(h + off::kResolution, o.resolution);
  detail::putF64(h + off::kProbHit, o.prob_hit);
  detail::putF64(h + off::kProbMiss, o.prob_miss);
  detail::putF64(h + off::kClampMin, o.clamp_min);
  detail::putF64(h + off::kClampMax, o.clamp_max);
  detail::putF64(h + off::kOccupancyThreshold, o.occupancy_threshold);
  detail::putF64(h + off::kTau, o.tau);
  detail::putF64(h + off::kMaxRange, o.max_range);
  detail::putF64(h + off::kNoReturnFreeLength, o.no_return_free_length);
  detail::putF64(h + off::kSigmaPose, o.sigma_pose);
  detail::putF64(h + off::kSpreadSigmas, o.spread_sigmas);
  detail::putF64(h + off::kFreeStopSigmas, o.free_stop_sigmas);
  detail::putU64(h + off::kSweepCount, static_cast<std::uint64_t>(grid.sweepCount()));
  detail::putU64(h + off::kBlockCount, blocks);
  detail::putU64(h + off::kFileBytes, file_bytes);
  out.write(h, sizeof h);
}

void writeBlock(const Block& block, ChecksummedWriter& out) {
  unsigned char fixed[detail::kPvgBlockFixedBytes];
  detail::putU32(fixed + 0, static_cast<std::uint32_t>(block.key().x));
  detail::putU32(fixed + 4, static_cast<std::uint32_t>(block.key().y));
  detail::putU32(fixed + 8, static_cast<std::uint32_t>(block.key().z));
  for (int w = 0; w < kMaskWords; ++w)
    detail::putU64(fixed + 12 + 8 * w, block.observed().words[w]);
  out.write(fixed, sizeof fixed);
  float logodds[kBlockCells];
  block.copyValues(logodds);
  unsigned char values[4 * kBlockCells];
  const int n = block.observedCount();
  for (int i = 0; i < n; ++i)
    detail::putF32(values + 4 * i, logodds[i]);
  out.write(values, 4 * static_cast<std::size_t>(n));
}

/// The blocks with observed cells in increasing key order (x, then y, then z): the grid's
/// allocation order depends on the thread count and the CPU's ray casting path, the file does
/// not, so one map gives one file.
std::vector<const Block*> blocksInKeyOrder(const VoxelGrid& grid) {
  std::vector<const Block*> order;
  order.reserve(grid.blocks().size());
  for (const Block& block : grid.blocks()) {
    if (block.observedCount() > 0)
      order.push_back(&block);
  }
  std::sort(order.begin(), order.end(), [](const Block* a, const Block* b) {
    const BlockKey& p = a->key();
    const BlockKey& q = b->key();
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  });
  return order;
}

}  // namespace

void saveMap(const VoxelGrid& grid, const std::string& path) {
  const std::vector<const Block*> order = blocksInKeyOrder(grid);
  const std::uint64_t blocks = order.size();
  std::uint64_t bytes = detail::kPvgHeaderBytes + detail::kPvgChecksumBytes;
  for (const Block* block : order)
    bytes += detail::kPvgBlockFixedBytes + 4 * static_cast<std::uint64_t>(block->observedCount());
  writeFileAtomically(
      path,
      [&](std::ostream& stream) {
        ChecksummedWriter out(stream);
        writeHeader(grid, blocks, bytes, out);
        for (const Block* block : order)
          writeBlock(*block, out);
        unsigned char crc[detail::kPvgChecksumBytes];
        detail::putU32(crc, out.crc());
        out.flush();
        stream.write(reinterpret_cast<const char*>(crc), sizeof crc);
        if (!stream)
          throw FileError(path, "write", "writing the map failed (disk full?)");
      },
      true);
}

}  // namespace pvgrid
