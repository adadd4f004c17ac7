#pragma once
// Control points of the colour maps (internal to pvgrid_scene).

#include <array>
#include <cstddef>

#include "pvgrid/scene/ColorMap.h"

namespace pvgrid::detail {

/// Number of control points per map.
constexpr std::size_t kControlCount = 17;
/// Table entry (of 0..255) at which each control point sits: every 16th entry and the last.
constexpr std::array<double, kControlCount> kControlIndex = {
    0, 16, 32, 48, 64, 80, 96, 112, 128, 144, 160, 176, 192, 208, 224, 240, 255};
/// RGB in [0, 1] at each control point.
using ControlPoints = std::array<std::array<double, 3>, kControlCount>;

/// The control points of `map` (Gray is computed, not tabulated: it returns viridis's).
const ControlPoints& controlPoints(ColorMapName map);

}  // namespace pvgrid::detail
