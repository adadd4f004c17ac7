#include "pvgrid/scene/ColorMap.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "ColorMapTables.h"
#include "pvgrid/Error.h"

namespace pvgrid {

const std::vector<ColorMapName>& allColorMaps() {
  static const std::vector<ColorMapName> maps = {
      ColorMapName::Viridis, ColorMapName::Cividis, ColorMapName::Magma, ColorMapName::Plasma,
      ColorMapName::Inferno, ColorMapName::Turbo,   ColorMapName::Gray};
  return maps;
}

const char* colorMapName(ColorMapName map) {
  switch (map) {
    case ColorMapName::Viridis:
      return "viridis";
    case ColorMapName::Cividis:
      return "cividis";
    case ColorMapName::Magma:
      return "magma";
    case ColorMapName::Plasma:
      return "plasma";
    case ColorMapName::Inferno:
      return "inferno";
    case ColorMapName::Turbo:
      return "turbo";
    case ColorMapName::Gray:
      return "gray";
  }
  return "viridis";
}

std::string colorMapNameList() {
  std::string list;
  for (const ColorMapName map : allColorMaps()) {
    if (!list.empty())
      list += ", ";
    list += colorMapName(map);
  }
  return list;
}

ColorMapName parseColorMap(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "grey")
    lower = "gray";
  for (const ColorMapName map : allColorMaps()) {
    if (lower == colorMapName(map))
      return map;
  }
  throw InvalidArgument("unknown colour map '" + name + "' (valid: " + colorMapNameList() + ")");
}

Rgb sampleColorMap(ColorMapName map, double t) {
  if (!(t > 0.0))
    t = 0.0;  // also NaN
  if (t > 1.0)
    t = 1.0;
  if (map == ColorMapName::Gray)
    return {t, t, t};
  const detail::ControlPoints& points = detail::controlPoints(map);
  // Control point i sits at table entry kControlIndex[i] of 255.
  const double entry = t * 255.0;
  std::size_t i = 0;
  while (i + 2 < detail::kControlCount && detail::kControlIndex[i + 1] <= entry)
    ++i;
  const double a = detail::kControlIndex[i];
  const double b = detail::kControlIndex[i + 1];
  const double s = std::clamp((entry - a) / (b - a), 0.0, 1.0);
  const auto& p = points[i];
  const auto& q = points[i + 1];
  return {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])};
}

double luma(const Rgb& color) {
  return 0.2126 * color.r + 0.7152 * color.g + 0.0722 * color.b;
}

}  // namespace pvgrid
