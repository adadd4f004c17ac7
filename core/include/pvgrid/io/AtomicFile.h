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

}  // namespace pvgrid
