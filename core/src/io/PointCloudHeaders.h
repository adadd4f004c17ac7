#pragma once
/// \file PointCloudHeaders.h
/// Private helper: checks the header of a PCD or PLY file against the file's size before PCL
/// reads it, because PCL's readers crash (null or out-of-range reads) on some damaged headers.

#include <string>

namespace pvgrid::io {

/// Throws ParseError (naming the header line) unless `path` has a consistent PCD header whose
/// data fits in the file.
void checkPcdHeader(const std::string& path);
/// Throws ParseError (naming the header line) unless `path` has a consistent PLY header whose
/// binary data (when its size is fixed) fits in the file.
void checkPlyHeader(const std::string& path);

}  // namespace pvgrid::io
