#pragma once
/// \file Units.h
/// Angle conversions used across pvgrid (angles are radians everywhere inside the core).

namespace pvgrid {

/// Pi, as a double.
inline constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians.
constexpr double degToRad(double degrees) {
  return degrees * kPi / 180.0;
}

/// Radians to degrees.
constexpr double radToDeg(double radians) {
  return radians * 180.0 / kPi;
}

}  // namespace pvgrid
