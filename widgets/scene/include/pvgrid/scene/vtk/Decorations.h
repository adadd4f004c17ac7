#pragma once
/// \file Decorations.h
/// The parts of a picture around the data: scalar bar, world axes with their scale, title.

#include <algorithm>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/scene/vtk/CloudActor.h"

class vtkProp;

namespace pvgrid {

/// Colours of text and lines on `background`.
Rgb foregroundColor(Background background);
/// The background colour itself.
Rgb backgroundColor(Background background);

/// A vertical scalar bar at the right edge of the viewport for `coloring`; `font_size` in pixels.
/// Given the viewport width (pixels), the bar moves left as far as its title and labels need.
vtkSmartPointer<vtkProp> buildScalarBar(const ScalarColoring& coloring, Background background,
                                        int font_size, int viewport_width = 0);
/// Where buildScalarBar puts the bar's left edge, as a share of the viewport width: 0.88, or
/// further left (not below 0.6) in a viewport too narrow for its title or labels.
double scalarBarLeft(const ScalarColoring& coloring, int font_size, int viewport_width);
/// The share of the viewport width, from the right, that a bar at `left` keeps free of data.
inline double scalarBarShare(double left) {
  return std::max(0.16, 1.04 - left);
}

/// A round axis length for data of largest extent `extent`: 1, 2 or 5 times a power of ten,
/// about a fifth of the extent.
double niceAxisLength(double extent);

/// World axes at the origin (x red, y green, z blue) of length niceAxisLength(bounds), and a
/// note in the bottom-left corner giving that length ("axes: 1 m").
std::vector<vtkSmartPointer<vtkProp>> buildAxes(const Aabb& bounds, Background background,
                                                int font_size);

/// `text` in the top-left corner.
vtkSmartPointer<vtkProp> buildTitle(const std::string& text, Background background, int font_size);

}  // namespace pvgrid
