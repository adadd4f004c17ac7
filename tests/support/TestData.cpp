#include "TestData.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace pvgrid::test {
namespace {

std::string env(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value ? value : fallback;
}

struct TemporaryDirectories {
  std::vector<std::filesystem::path> paths;
  ~TemporaryDirectories() {
    std::error_code ignored;
    for (const auto& p : paths)
      std::filesystem::remove_all(p, ignored);
  }
};

}  // namespace

std::string sourcePath(const std::string& relative) {
  return (std::filesystem::path(env("PVGRID_SOURCE_DIR", PVGRID_TEST_SOURCE_DIR)) / relative)
      .string();
}

std::string binaryPath(const std::string& relative) {
  return (std::filesystem::path(env("PVGRID_BINARY_DIR", PVGRID_TEST_BINARY_DIR)) / relative)
      .string();
}

std::string realDataPath(const std::string& relative) {
  const std::filesystem::path root = env("PVGRID_REALDATA_DIR", PVGRID_TEST_REALDATA_DIR);
  if (!std::filesystem::is_directory(root))
    return {};
  return (root / relative).string();
}

std::string temporaryDirectory(const std::string& name) {
  static TemporaryDirectories registry;
  const auto base = std::filesystem::temp_directory_path() /
                    ("pvgrid-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  registry.paths.push_back(base);
  return base.string();
}

}  // namespace pvgrid::test
