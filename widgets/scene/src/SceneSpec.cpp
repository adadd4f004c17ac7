#include "pvgrid/scene/SceneSpec.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "pvgrid/Error.h"
#include "pvgrid/io/NumberText.h"

namespace pvgrid {
namespace {

std::string lowered(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

const char* colorByName(ColorBy color_by) {
  switch (color_by) {
    case ColorBy::Height:
      return "height";
    case ColorBy::Intensity:
      return "intensity";
    case ColorBy::Range:
      return "range";
    case ColorBy::Stop:
      return "stop";
  }
  return "height";
}

ColorBy parseColorBy(const std::string& name) {
  const std::string n = lowered(name);
  for (const ColorBy c : {ColorBy::Height, ColorBy::Intensity, ColorBy::Range, ColorBy::Stop}) {
    if (n == colorByName(c))
      return c;
  }
  throw InvalidArgument("unknown colouring '" + name + "' (valid: height, intensity, range, stop)");
}

const char* cameraPresetName(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Top:
      return "top";
    case CameraPreset::Front:
      return "front";
    case CameraPreset::Side:
      return "side";
    case CameraPreset::Iso:
      return "iso";
  }
  return "iso";
}

CameraPreset parseCameraPreset(const std::string& name) {
  const std::string n = lowered(name);
  for (const CameraPreset p :
       {CameraPreset::Top, CameraPreset::Front, CameraPreset::Side, CameraPreset::Iso}) {
    if (n == cameraPresetName(p))
      return p;
  }
  throw InvalidArgument("unknown camera '" + name + "' (valid: top, front, side, iso)");
}

Background parseBackground(const std::string& name) {
  const std::string n = lowered(name);
  if (n == "white")
    return Background::White;
  if (n == "dark")
    return Background::Dark;
  throw InvalidArgument("unknown background '" + name + "' (valid: white, dark)");
}

SlicePlane parseSlicePlane(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw InvalidArgument("--slice must be X,Y,Z:NX,NY,NZ (a point and a normal), got '" + text +
                          "'");
  const std::vector<double> p = parseNumberList(text.substr(0, colon), 3, "--slice point");
  const std::vector<double> n = parseNumberList(text.substr(colon + 1), 3, "--slice normal");
  SlicePlane plane;
  plane.point = {p[0], p[1], p[2]};
  plane.normal = {n[0], n[1], n[2]};
  if (!(plane.normal.norm() > 0.0) || !plane.normal.allFinite())
    throw InvalidArgument("--slice normal must not be zero");
  return plane;
}

void parseImageSize(const std::string& text, int& width, int& height) {
  const std::string n = lowered(text);
  const auto x = n.find('x');
  const auto bad = [&] {
    return InvalidArgument("image size must be WxH with W and H in 16..8192, got '" + text + "'");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= n.size())
    throw bad();
  const std::string ws = n.substr(0, x);
  const std::string hs = n.substr(x + 1);
  const auto digits = [](const std::string& s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (!digits(ws) || !digits(hs) || ws.size() > 5 || hs.size() > 5)
    throw bad();
  const int w = std::atoi(ws.c_str());
  const int h = std::atoi(hs.c_str());
  if (w < 16 || h < 16 || w > 8192 || h > 8192)
    throw bad();
  width = w;
  height = h;
}

}  // namespace pvgrid
