#include "pvgrid/io/AtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <unistd.h>
#endif

#include "pvgrid/Error.h"

namespace pvgrid {
namespace {

namespace fs = std::filesystem;

/// A name for the temporary file beside `path`, unique within this process and across processes.
fs::path temporaryPathFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
#if defined(__unix__) || defined(__APPLE__)
  const long pid = static_cast<long>(::getpid());
#else
  const long pid = 0;
#endif
  fs::path temp = target;
  temp += ".tmp-" + std::to_string(pid) + "-" + std::to_string(counter++);
  // Keep the extension at the end: PCL picks nothing by name, but people looking at it do.
  temp += target.extension();
  return temp;
}

/// Flushes the file's data to the disk, so that the rename never exposes an empty file.
void syncFile(const fs::path& path) {
#if defined(__unix__) || defined(__APPLE__)
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
#else
  (void)path;
#endif
}

/// FileError for a temporary file that could not be opened, with the system's reason (errno).
[[noreturn]] void throwCannotCreate(const std::string& path, const fs::path& temp) {
  const int error = errno;
  throw FileError(path, "write", "cannot create '" + temp.string() + "': " + std::strerror(error));
}

void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove(path, ignored);
}

void commit(const fs::path& temp, const std::string& path) {
  syncFile(temp);
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) {
    removeQuietly(temp);
    throw FileError(path, "write", "renaming the temporary file failed: " + ec.message());
  }
}

}  // namespace

void checkWritableFile(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw FileError(path, "write",
                    fs::exists(parent, ec) ? "'" + parent.string() + "' is a file, not a folder"
                                           : "folder '" + parent.string() + "' does not exist");
  }
  if (fs::is_directory(path, ec))
    throw FileError(path, "write", "it is a folder");
}

void checkWritableFolder(const std::string& path) {
  // "DIR/" and "DIR/." name DIR; a file anywhere along the path refuses it ("a-file/report").
  fs::path target = fs::path(path).lexically_normal();
  while (!target.empty() && (target.filename().empty() || target.filename() == "."))
    target = target.parent_path();
  for (fs::path at = target; !at.empty(); at = at.parent_path()) {
    std::error_code ec;
    const fs::file_status status = fs::status(at, ec);
    if (ec == std::errc::not_a_directory)
      continue;  // a file further up: named when the walk reaches it
    if (fs::exists(status) && !fs::is_directory(status)) {
      throw FileError(path, "write",
                      at == target ? "it is a file, and a folder of outputs is needed here"
                                   : "'" + at.string() + "' is a file, not a folder");
    }
    if (fs::exists(status))
      return;  // an existing folder: the rest is created below it
    if (at == at.parent_path())
      return;
  }
}

namespace {

/// Writes `path`'s new content through `write` into a new temporary file beside it and returns
/// the temporary's path; on failure removes it and throws.
fs::path writeTemporary(const std::string& path, const std::function<void(std::ostream&)>& write,
                        bool binary) {
  checkWritableFile(path);
  const fs::path temp = temporaryPathFor(path);
  try {
    std::ofstream out(temp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out)
      throwCannotCreate(path, temp);
    write(out);
    out.flush();
    if (!out)
      throw FileError(path, "write", "writing failed (disk full?)");
    out.close();
    if (out.fail())
      throw FileError(path, "write", "closing the file failed");
  } catch (...) {
    removeQuietly(temp);
    throw;
  }
  return temp;
}

/// writeTemporary for writers that need a file name instead of a stream.
fs::path writeTemporaryByPath(const std::string& path,
                              const std::function<void(const std::string&)>& write) {
  checkWritableFile(path);
  const fs::path temp = temporaryPathFor(path);
  {
    // Created here first, so an unwritable place is reported with its reason rather than by
    // the library writer (PCL, VTK), which prints its own messages.
    std::ofstream probe(temp, std::ios::binary | std::ios::trunc);
    if (!probe)
      throwCannotCreate(path, temp);
  }
  try {
    write(temp.string());
    std::error_code ec;
    if (!fs::is_regular_file(temp, ec) || fs::file_size(temp, ec) == 0)
      throw FileError(path, "write", "nothing was written");
  } catch (...) {
    removeQuietly(temp);
    throw;
  }
  return temp;
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                         bool binary) {
  commit(writeTemporary(path, write, binary), path);
}

void writeFileAtomicallyByPath(const std::string& path,
                               const std::function<void(const std::string&)>& write) {
  commit(writeTemporaryByPath(path, write), path);
}

AtomicFileSet::~AtomicFileSet() {
  for (const auto& [temp, target] : staged_)
    removeQuietly(temp);
}

void AtomicFileSet::stage(const std::string& path, const std::function<void(std::ostream&)>& write,
                          bool binary) {
  staged_.emplace_back(writeTemporary(path, write, binary), path);
}

void AtomicFileSet::stageByPath(const std::string& path,
                                const std::function<void(const std::string&)>& write) {
  staged_.emplace_back(writeTemporaryByPath(path, write), path);
}

void AtomicFileSet::commit() {
  // Each rename takes its temporary out of the set first, so a failure leaves only the ones
  // not yet renamed for the destructor to remove.
  std::vector<std::pair<fs::path, std::string>> staged;
  staged.swap(staged_);
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      ::pvgrid::commit(staged[i].first, staged[i].second);
    } catch (...) {
      staged_.assign(staged.begin() + std::ptrdiff_t(i) + 1, staged.end());
      throw;
    }
  }
}

}  // namespace pvgrid
