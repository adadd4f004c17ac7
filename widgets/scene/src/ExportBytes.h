#pragma once
/// \file ExportBytes.h
/// Little-endian binary encoding for the exporters (PLY, STL, glTF), independent of the host's
/// byte order. Internal to the scene library.

#include <cstdint>
#include <cstring>
#include <string>

namespace pvgrid::detail {

/// Appends an unsigned 32-bit integer, little endian.
inline void appendU32(std::string& bytes, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF),
                     static_cast<char>((v >> 16) & 0xFF), static_cast<char>((v >> 24) & 0xFF)};
  bytes.append(b, 4);
}

/// Appends an unsigned 16-bit integer, little endian.
inline void appendU16(std::string& bytes, std::uint16_t v) {
  const char b[2] = {static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF)};
  bytes.append(b, 2);
}

/// Appends one byte.
inline void appendU8(std::string& bytes, std::uint8_t v) {
  bytes.push_back(static_cast<char>(v));
}

/// Appends an IEEE-754 single, little endian.
inline void appendF32(std::string& bytes, float f) {
  std::uint32_t v = 0;
  std::memcpy(&v, &f, sizeof v);
  appendU32(bytes, v);
}

}  // namespace pvgrid::detail
