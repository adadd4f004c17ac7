#pragma once
/// \file TestData.h
/// Where tests find their data: the source tree, the build tree and the shared real data.

#include <string>

namespace pvgrid::test {

/// Absolute path of a file in the source tree (`relative` from the repository root).
std::string sourcePath(const std::string& relative);
/// Absolute path of a file in the build tree.
std::string binaryPath(const std::string& relative);
/// Absolute path inside ../shared/realdata (empty string when the folder is absent).
std::string realDataPath(const std::string& relative);
/// A fresh empty temporary directory, removed at process exit.
std::string temporaryDirectory(const std::string& name);

}  // namespace pvgrid::test
