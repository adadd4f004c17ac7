#pragma once
/// \file FileBytes.h
/// Reading a whole file into memory, with the errors every reader of the core reports the same
/// way. Private to the core.

#include <string>

namespace pvgrid::io {

/// The bytes of the file at `path`. Throws FileError when it is a folder, does not exist or
/// cannot be read (naming the reason).
std::string readFileBytes(const std::string& path);

}  // namespace pvgrid::io
