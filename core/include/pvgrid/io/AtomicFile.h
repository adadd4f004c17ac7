#pragma once
/// \file AtomicFile.h
/// Writing files so that a crash never leaves a damaged one: write a temporary file beside the
/// target, flush it, then rename it over the target.

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace pvgrid {

/// Calls `write` with a stream to a temporary file next to `path`, then renames it to `path`.
/// On any failure (including an exception from `write`) the temporary file is removed, the old
/// file at `path` stays as it was, and FileError (or the original exception) is thrown.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                         bool binary = false);

/// Like writeFileAtomically, for writers that need a file name instead of a stream (PCL):
/// `write` is given the path of the temporary file to create.
void writeFileAtomicallyByPath(const std::string& path,
                               const std::function<void(const std::string& temporary_path)>& write);

/// Several files written as one (a dataset's manifest and sweeps, a folder of step images):
/// `stage` writes each file to a temporary beside its target, and `commit` renames them over
/// their targets in the order they were staged. Until `commit` no target changes: when a write
/// fails (stage throws) or the set is destroyed before `commit`, the temporaries are removed and
/// every target stays as it was. Each target is checked as by checkWritableFile when staged.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  /// Removes the temporaries of a set that was not committed.
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;

  /// Writes `path`'s new content through `write` into a temporary file.
  void stage(const std::string& path, const std::function<void(std::ostream&)>& write,
             bool binary = false);
  /// As stage, for writers that need a file name (`write` creates the temporary file).
  void stageByPath(const std::string& path,
                   const std::function<void(const std::string& temporary_path)>& write);
  /// Renames every staged file over its target, in staging order. Throws FileError naming the
  /// target whose rename failed (the ones before it are replaced, the rest keep their content).
  void commit();

 private:
  /// (temporary, target) of each staged file.
  std::vector<std::pair<std::filesystem::path, std::string>> staged_;
};

/// Throws FileError (naming `path`) unless a file could be written at `path`: its folder exists
/// and `path` is not itself a folder. Commands call it for every output before any work.
void checkWritableFile(const std::string& path);

/// Throws FileError (naming `path`) unless `path` is a folder or names none yet (a folder of
/// outputs, created when missing): an existing file there is refused.
void checkWritableFolder(const std::string& path);

}  // namespace pvgrid
