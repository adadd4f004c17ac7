/// \file PvgFileFormat.cpp
/// CRC-32 of the .pvg trailer (IEEE 802.3 polynomial, reflected), slicing by 8: eight bytes per
/// step through eight tables, the same value as the byte-wise table method.

#include "PvgFileFormat.h"

#include <array>
#include <cstring>

namespace pvgrid::detail {
namespace {

using CrcTables = std::array<std::array<std::uint32_t, 256>, 8>;

CrcTables makeCrcTables() {
  CrcTables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i) {
    for (int s = 1; s < 8; ++s)
      t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFu];
  }
  return t;
}

}  // namespace

void Crc32::update(const void* data, std::size_t n) {
  static const CrcTables kT = makeCrcTables();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = state_;
  for (; n >= 8; n -= 8, p += 8) {
    // Little-endian assembly of the bytes, independent of the host's byte order.
    const std::uint32_t lo = (std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                              std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24) ^
                             c;
    const std::uint32_t hi = std::uint32_t(p[4]) | std::uint32_t(p[5]) << 8 |
                             std::uint32_t(p[6]) << 16 | std::uint32_t(p[7]) << 24;
    c = kT[7][lo & 0xFFu] ^ kT[6][(lo >> 8) & 0xFFu] ^ kT[5][(lo >> 16) & 0xFFu] ^ kT[4][lo >> 24] ^
        kT[3][hi & 0xFFu] ^ kT[2][(hi >> 8) & 0xFFu] ^ kT[1][(hi >> 16) & 0xFFu] ^ kT[0][hi >> 24];
  }
  for (; n > 0; --n, ++p)
    c = kT[0][(c ^ *p) & 0xFFu] ^ (c >> 8);
  state_ = c;
}

}  // namespace pvgrid::detail
