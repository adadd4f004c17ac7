/// \file PvgFileFormat.cpp
/// CRC-32 of the .pvg trailer.

#include "PvgFileFormat.h"

#include <array>

namespace pvgrid::detail {
namespace {

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}

}  // namespace

void Crc32::update(const void* data, std::size_t n) {
  static const std::array<std::uint32_t, 256> kTable = makeCrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = state_;
  for (std::size_t i = 0; i < n; ++i)
    c = kTable[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
  state_ = c;
}

}  // namespace pvgrid::detail
