#pragma once
/// \file IoTestSupport.h
/// Small helpers shared by the io tests: writing and reading whole files, catching errors.

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "pvgrid/Error.h"

namespace pvgrid::test {

/// Writes `text` to `path` byte for byte.
inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// The bytes of a file.
inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

/// Runs `action` and returns the message of the pvgrid::Error it throws ("" when none).
inline std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const pvgrid::Error& e) {
    return e.what();
  }
  return {};
}

}  // namespace pvgrid::test
