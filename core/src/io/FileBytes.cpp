#include "FileBytes.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "pvgrid/Error.h"

namespace pvgrid::io {

std::string readFileBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw FileError(path, "open", "it is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw FileError(path, "open",
                    std::filesystem::exists(path, ec) ? std::strerror(error) : "no such file");
  }
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad())
    throw FileError(path, "read", "reading failed");
  return data;
}

}  // namespace pvgrid::io
