#pragma once
/// \file Version.h
/// The library's version, as a string.

namespace pvgrid {

/// pvgrid's version ("MAJOR.MINOR.PATCH").
const char* version();

}  // namespace pvgrid
