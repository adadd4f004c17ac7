#pragma once
/// \file ColorMap.h
/// Named colour maps for scalar colouring: perceptually uniform, colour-blind safe ones first
/// (viridis, the default, and cividis), then magma, plasma, inferno, turbo and gray.

#include <string>
#include <vector>

namespace pvgrid {

/// The colour maps pvgrid draws with.
enum class ColorMapName { Viridis, Cividis, Magma, Plasma, Inferno, Turbo, Gray };

/// A colour with channels in [0, 1] (sRGB, gamma encoded).
struct Rgb {
  /// Red.
  double r = 0.0;
  /// Green.
  double g = 0.0;
  /// Blue.
  double b = 0.0;
};

/// Every colour map, in the order help texts list them.
const std::vector<ColorMapName>& allColorMaps();
/// Lower-case name ("viridis").
const char* colorMapName(ColorMapName map);
/// The map called `name` (case-insensitive); throws InvalidArgument naming the valid ones.
ColorMapName parseColorMap(const std::string& name);
/// "viridis, cividis, ...": for help and error texts.
std::string colorMapNameList();

/// The colour of `map` at t in [0, 1] (clamped; NaN gives the t = 0 colour), linear between the
/// control points taken from the published 256-entry tables.
Rgb sampleColorMap(ColorMapName map, double t);

/// Luma Y' = 0.2126 R' + 0.7152 G' + 0.0722 B' of a gamma-encoded colour (Rec. 709 weights).
double luma(const Rgb& color);

}  // namespace pvgrid
