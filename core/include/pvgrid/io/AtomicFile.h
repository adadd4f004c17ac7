#pragma once
/// \file AtomicFile.h
/// Writing files so that a crash never leaves a damaged one: write a temporary file beside the
/// target, flush it, then rename it over the target.

#include <functional>
#include <ostream>
#include <string>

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

/// Throws FileError (naming `path`) unless a file could be written at `path`: its folder exists
/// and `path` is not itself a folder. Commands call it for every output before any work.
void checkWritableFile(const std::string& path);

/// Throws FileError (naming `path`) unless `path` is a folder or names none yet (a folder of
/// outputs, created when missing): an existing file there is refused.
void checkWritableFolder(const std::string& path);

}  // namespace pvgrid
