#include "pvgrid/scene/vtk/Decorations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <sstream>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

namespace pvgrid {
namespace {

void styleText(vtkTextProperty* text, Background background, int font_size) {
  const Rgb fg = foregroundColor(background);
  text->SetColor(fg.r, fg.g, fg.b);
  text->SetFontSize(font_size);
  text->SetFontFamilyToArial();
  text->BoldOff();
  text->ItalicOff();
  text->ShadowOff();
}

std::string formatLength(double metres) {
  std::ostringstream out;
  if (metres >= 1.0) {
    out << static_cast<long long>(std::lround(metres)) << " m";
  } else if (metres >= 0.01) {
    out << static_cast<long long>(std::lround(metres * 100.0)) << " cm";
  } else {
    out << std::setprecision(3) << metres * 1000.0 << " mm";
  }
  return out.str();
}

}  // namespace

Rgb foregroundColor(Background background) {
  return background == Background::White ? Rgb{0.1, 0.1, 0.1} : Rgb{0.92, 0.92, 0.92};
}

Rgb backgroundColor(Background background) {
  return background == Background::White ? Rgb{1.0, 1.0, 1.0} : Rgb{0.11, 0.12, 0.14};
}

namespace {

/// The bar's label format: whole numbers for categories; otherwise two decimals, or as many as
/// keep its five labels apart (p in (0.97, 1]: 0.970, 0.978, ... instead of 0.98 twice).
std::string labelFormat(const ScalarColoring& coloring) {
  if (coloring.categories > 1)
    return "%.0f";
  const double step = (coloring.max - coloring.min) / 4.0;
  int decimals = 2;
  if (step > 0.0 && std::isfinite(step))
    decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step))), 2, 6);
  return "%." + std::to_string(decimals) + "f";
}

/// The top of the bar's value range (the last category's index for categories).
double barMax(const ScalarColoring& coloring) {
  return coloring.categories > 1 ? coloring.categories - 1 : coloring.max;
}

}  // namespace

double scalarBarLeft(const ScalarColoring& coloring, int font_size, int viewport_width) {
  double x = 0.88;
  if (viewport_width <= 0)
    return x;
  // Move left until the title (centred over the bar) and the labels (right of the bar, about
  // 0.6 font sizes per character) end inside the viewport.
  const double width = static_cast<double>(viewport_width);
  const double title = 0.6 * font_size * static_cast<double>(coloring.title.size()) / width;
  std::size_t label_chars = 0;
  for (const double value : {coloring.min, barMax(coloring)}) {
    char text[64];
    std::snprintf(text, sizeof text, labelFormat(coloring).c_str(), value);
    label_chars = std::max(label_chars, std::strlen(text));
  }
  const double bar_width = 0.1 * 0.25;  // the bar's width (0.1) times its bar ratio
  const double labels = (0.6 * font_size * static_cast<double>(label_chars) + 8.0) / width;
  return std::max(0.6, std::min({x, 0.99 - 0.05 - 0.5 * title, 0.99 - bar_width - labels}));
}

vtkSmartPointer<vtkProp> buildScalarBar(const ScalarColoring& coloring, Background background,
                                        int font_size, int viewport_width) {
  vtkNew<vtkLookupTable> table;
  const int entries = coloring.categories > 1 ? coloring.categories : 256;
  table->SetNumberOfTableValues(entries);
  const double max = barMax(coloring);
  table->SetRange(coloring.min, max > coloring.min ? max : coloring.min + 1.0);
  for (int i = 0; i < entries; ++i) {
    const double t = entries > 1 ? static_cast<double>(i) / (entries - 1) : 0.0;
    const Rgb c = sampleColorMap(coloring.color_map, t);
    table->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  table->Build();

  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(table);
  bar->SetTitle(coloring.title.c_str());
  bar->SetOrientationToVertical();
  bar->SetNumberOfLabels(coloring.categories > 1 ? std::min(coloring.categories, 6) : 5);
  bar->SetLabelFormat(labelFormat(coloring).c_str());
  bar->SetMaximumNumberOfColors(entries);
  bar->UnconstrainedFontSizeOn();
  bar->SetBarRatio(0.25);
  // Room between the title and the bar: the top label is centred on the bar's end, so half a
  // label's height lies above it, and a title's descenders ("p") must stay clear of that.
  bar->SetVerticalTitleSeparation(2 + (3 * font_size) / 5);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  const double x = scalarBarLeft(coloring, font_size, viewport_width);
  bar->GetPositionCoordinate()->SetValue(x, 0.12);
  bar->SetWidth(0.1);
  bar->SetHeight(0.76);
  styleText(bar->GetTitleTextProperty(), background, font_size);
  styleText(bar->GetLabelTextProperty(), background, font_size);
  return bar;
}

double niceAxisLength(double extent) {
  if (!(extent > 0.0) || !std::isfinite(extent))
    return 1.0;
  const double target = extent / 5.0;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  const double m = target / decade;
  const double step = m < 1.5 ? 1.0 : (m < 3.5 ? 2.0 : (m < 7.5 ? 5.0 : 10.0));
  return step * decade;
}

std::vector<vtkSmartPointer<vtkProp>> buildAxes(const Aabb& bounds, Background background,
                                                int font_size) {
  const double extent = bounds.isEmpty() ? 1.0 : (bounds.max - bounds.min).maxCoeff();
  const double length = niceAxisLength(extent);

  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  const unsigned char axis_colors[3][3] = {{213, 40, 40}, {30, 150, 60}, {40, 80, 220}};
  for (int axis = 0; axis < 3; ++axis) {
    double end[3] = {0.0, 0.0, 0.0};
    end[axis] = length;
    const vtkIdType a = points->InsertNextPoint(0.0, 0.0, 0.0);
    const vtkIdType b = points->InsertNextPoint(end);
    const vtkIdType ids[2] = {a, b};
    lines->InsertNextCell(2, ids);
    colors->InsertNextTypedTuple(axis_colors[axis]);
    colors->InsertNextTypedTuple(axis_colors[axis]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetPointData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  auto axes = vtkSmartPointer<vtkActor>::New();
  axes->SetMapper(mapper);
  axes->GetProperty()->SetLineWidth(2.0f);
  axes->GetProperty()->LightingOff();

  auto note = vtkSmartPointer<vtkTextActor>::New();
  note->SetInput(("axes x y z: " + formatLength(length)).c_str());
  styleText(note->GetTextProperty(), background, font_size);
  note->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  note->GetPositionCoordinate()->SetValue(0.02, 0.02);
  return {axes, note};
}

vtkSmartPointer<vtkProp> buildTitle(const std::string& text, Background background, int font_size) {
  auto title = vtkSmartPointer<vtkTextActor>::New();
  title->SetInput(text.c_str());
  styleText(title->GetTextProperty(), background, font_size);
  title->GetTextProperty()->SetVerticalJustificationToTop();
  title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  title->GetPositionCoordinate()->SetValue(0.02, 0.97);
  return title;
}

}  // namespace pvgrid
