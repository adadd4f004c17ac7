#pragma once
/// \file TextFormat.h
/// Private helper of the text writers: locale-independent, deterministic number printing
/// (std::to_chars), so that written files are bit-for-bit reproducible.

#include <charconv>
#include <string>

namespace pvgrid::io {

/// Appends the shortest text that reads back as exactly `value`.
inline void appendShortest(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

/// Appends the shortest text that reads back as exactly the float `value`.
inline void appendShortest(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

/// Appends `value` with exactly `decimals` digits after the point (no exponent).
inline void appendFixed(std::string& out, double value, int decimals) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec == std::errc()) {
    out.append(buffer, result.ptr);
  } else {
    appendShortest(out, value);  // astronomically large: cannot happen for ranges
  }
}

/// The shortest round-trip text of `value`.
inline std::string shortest(double value) {
  std::string out;
  appendShortest(out, value);
  return out;
}

}  // namespace pvgrid::io
