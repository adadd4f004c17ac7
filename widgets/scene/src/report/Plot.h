#pragma once
/// \file Plot.h
/// Line plots rasterised into an RgbImage without any GUI toolkit: axes with ticks, a title,
/// axis labels and a legend in the built-in bitmap font.

#include <string>
#include <vector>

#include "BitmapFont.h"
#include "pvgrid/scene/Image.h"

namespace pvgrid::report {

/// One line of a plot (points with a non-finite y are left out).
struct Series {
  /// Legend text.
  std::string name;
  /// x values.
  std::vector<double> x;
  /// y values, one per x.
  std::vector<double> y;
  /// Line colour.
  Rgb color;
};

/// What to draw.
struct PlotSpec {
  /// Title above the plot.
  std::string title;
  /// Label under the x axis.
  std::string x_label;
  /// Label beside the y axis.
  std::string y_label;
  /// The lines.
  std::vector<Series> series;
  /// Include y = 0 in the range.
  bool y_from_zero = true;
  /// Shown in the middle when there is nothing to plot.
  std::string empty_note = "no data";
};

/// The i-th colour of a fixed palette (distinct, colour-blind friendly).
Rgb paletteColor(int i);

/// Renders `spec` into a width x height image (white background).
RgbImage renderPlot(const PlotSpec& spec, int width = 720, int height = 420);

}  // namespace pvgrid::report
