#pragma once
/// \file PvgFileFormat.h
/// The .pvg byte layout (docs/formats.md, "Map files (.pvg)"), CRC-32 and little-endian
/// helpers. Private to the map file code.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace pvgrid::detail {

/// The 8 magic bytes every .pvg starts with.
inline constexpr char kPvgMagic[8] = {'P', 'V', 'G', 'R', 'I', 'D', '\0', '\0'};
/// Bytes of the fixed header (magic to file_bytes), where the first block starts.
inline constexpr std::size_t kPvgHeaderBytes = 136;
/// Bytes of a block before its values: key (3 x int32) and observed mask (8 x uint64).
inline constexpr std::size_t kPvgBlockFixedBytes = 12 + 64;
/// Bytes of the trailing checksum.
inline constexpr std::size_t kPvgChecksumBytes = 4;

/// Byte offsets of the header fields.
namespace pvg_offset {
inline constexpr std::size_t kVersion = 8;
inline constexpr std::size_t kMode = 12;
inline constexpr std::size_t kResolution = 16;
inline constexpr std::size_t kProbHit = 24;
inline constexpr std::size_t kProbMiss = 32;
inline constexpr std::size_t kClampMin = 40;
inline constexpr std::size_t kClampMax = 48;
inline constexpr std::size_t kOccupancyThreshold = 56;
inline constexpr std::size_t kTau = 64;
inline constexpr std::size_t kMaxRange = 72;
inline constexpr std::size_t kNoReturnFreeLength = 80;
inline constexpr std::size_t kSigmaPose = 88;
inline constexpr std::size_t kSpreadSigmas = 96;
inline constexpr std::size_t kFreeStopSigmas = 104;
inline constexpr std::size_t kSweepCount = 112;
inline constexpr std::size_t kBlockCount = 120;
inline constexpr std::size_t kFileBytes = 128;
}  // namespace pvg_offset

/// Running CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, as zlib's crc32).
class Crc32 {
 public:
  /// Adds `n` bytes.
  void update(const void* data, std::size_t n);
  /// The CRC of all bytes added so far.
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

/// Stores `v` little-endian at `out`.
inline void putU32(unsigned char* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i)
    out[i] = static_cast<unsigned char>(v >> (8 * i));
}
/// Stores `v` little-endian at `out`.
inline void putU64(unsigned char* out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i)
    out[i] = static_cast<unsigned char>(v >> (8 * i));
}
/// Stores the IEEE-754 bits of `v` little-endian at `out`.
inline void putF64(unsigned char* out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  putU64(out, bits);
}
/// Stores the IEEE-754 bits of `v` little-endian at `out`.
inline void putF32(unsigned char* out, float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  putU32(out, bits);
}
/// Reads a little-endian uint32.
inline std::uint32_t getU32(const unsigned char* in) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i)
    v |= std::uint32_t(in[i]) << (8 * i);
  return v;
}
/// Reads a little-endian uint64.
inline std::uint64_t getU64(const unsigned char* in) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= std::uint64_t(in[i]) << (8 * i);
  return v;
}
/// Reads a little-endian IEEE-754 double.
inline double getF64(const unsigned char* in) {
  const std::uint64_t bits = getU64(in);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
/// Reads a little-endian IEEE-754 float.
inline float getF32(const unsigned char* in) {
  const std::uint32_t bits = getU32(in);
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

}  // namespace pvgrid::detail
