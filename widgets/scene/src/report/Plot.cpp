#include "Plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace pvgrid::report {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kGrid{225, 225, 225};

void line(RgbImage& image, double x0, double y0, double x1, double y1, Rgb color, int width = 1) {
  const int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
    const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -(width / 2); dy <= width / 2; ++dy)
      for (int dx = -(width / 2); dx <= width / 2; ++dx)
        putPixel(image, x + dx, y + dy, color);
  }
}

void marker(RgbImage& image, double x, double y, Rgb color) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      putPixel(image, static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(y)) + dy,
               color);
}

/// A "nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks over `range`.
double tickStep(double range, int count) {
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (raw <= m * magnitude)
      return m * magnitude;
  }
  return 10.0 * magnitude;
}

std::string tickLabel(double v, double step) {
  char text[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(text, sizeof text, "%.*f", std::min(decimals, 6), v);
  return text;
}

}  // namespace

Rgb paletteColor(int i) {
  static const Rgb kPalette[] = {{0, 114, 178}, {213, 94, 0},   {0, 158, 115},   {204, 121, 167},
                                 {230, 159, 0}, {86, 180, 233}, {120, 120, 120}, {0, 0, 0}};
  return kPalette[static_cast<std::size_t>(i) % (sizeof kPalette / sizeof kPalette[0])];
}

RgbImage renderPlot(const PlotSpec& spec, int width, int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(static_cast<std::size_t>(width) * height * 3, 255);
  const int left = 70, right = 170, top = 36, bottom = 48;
  const int x0 = left, x1 = width - right, y0 = height - bottom, y1 = top;
  drawText(image, (width - textWidth(spec.title, 2)) / 2, 8, spec.title, kBlack, 2);
  drawText(image, x0 + (x1 - x0 - textWidth(spec.x_label)) / 2, height - 16, spec.x_label, kBlack);
  drawText(image, 10, y0 - (y0 - y1 - textWidth(spec.y_label)) / 2, spec.y_label, kBlack, 1, true);

  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for (const Series& s : spec.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
        continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  }
  line(image, x0, y0, x1, y0, kBlack);
  line(image, x0, y0, x0, y1, kBlack);
  if (!(xmin <= xmax)) {
    drawText(image, (x0 + x1 - textWidth(spec.empty_note, 2)) / 2, (y0 + y1) / 2, spec.empty_note,
             kBlack, 2);
    return image;
  }
  if (spec.y_from_zero) {
    ymin = std::min(ymin, 0.0);
    ymax = std::max(ymax, 0.0);
  }
  if (xmax - xmin < 1e-12) {
    xmin -= 0.5;
    xmax += 0.5;
  }
  if (ymax - ymin < 1e-12) {
    ymax += 0.5 * std::max(1e-6, std::abs(ymax));
    ymin -= spec.y_from_zero && ymin >= 0.0 ? 0.0 : 0.5 * std::max(1e-6, std::abs(ymin));
    if (ymax - ymin < 1e-12)
      ymax = ymin + 1.0;
  }
  ymax += 0.05 * (ymax - ymin);
  const auto px = [&](double x) { return x0 + (x - xmin) / (xmax - xmin) * (x1 - x0); };
  const auto py = [&](double y) { return y0 - (y - ymin) / (ymax - ymin) * (y0 - y1); };

  const double ystep = tickStep(ymax - ymin, 6);
  for (double v = std::ceil(ymin / ystep) * ystep; v <= ymax + 1e-12; v += ystep) {
    const double y = py(v);
    line(image, x0 + 1, y, x1, y, kGrid);
    line(image, x0 - 4, y, x0, y, kBlack);
    const std::string label = tickLabel(std::abs(v) < ystep * 1e-6 ? 0.0 : v, ystep);
    drawText(image, x0 - 8 - textWidth(label), static_cast<int>(y) - 3, label, kBlack);
  }
  const double xstep = std::max(tickStep(xmax - xmin, 8), xmax - xmin >= 1.0 ? 1.0 : 0.0);
  for (double v = std::ceil(xmin / xstep) * xstep; v <= xmax + 1e-12; v += xstep) {
    const double x = px(v);
    line(image, x, y0, x, y0 + 4, kBlack);
    const std::string label = tickLabel(v, xstep);
    drawText(image, static_cast<int>(x) - textWidth(label) / 2, y0 + 8, label, kBlack);
  }
  for (std::size_t n = 0; n < spec.series.size(); ++n) {
    const Series& s = spec.series[n];
    bool have_previous = false;
    double last_x = 0.0, last_y = 0.0;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        have_previous = false;
        continue;
      }
      const double x = px(s.x[i]), y = py(s.y[i]);
      if (have_previous)
        line(image, last_x, last_y, x, y, s.color, 2);
      marker(image, x, y, s.color);
      last_x = x;
      last_y = y;
      have_previous = true;
    }
    const int ly = top + 8 + static_cast<int>(n) * 16;
    line(image, x1 + 12, ly + 3, x1 + 32, ly + 3, s.color, 3);
    drawText(image, x1 + 38, ly, s.name, kBlack);
  }
  return image;
}

}  // namespace pvgrid::report
