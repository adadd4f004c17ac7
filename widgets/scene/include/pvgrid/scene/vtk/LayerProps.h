#pragma once
/// \file LayerProps.h
/// What a layer builder returns: the props to add to a renderer, the colouring the scalar bar
/// should show (if any) and the world bounds of what was drawn. VTK types are forward-declared.

#include <cstddef>
#include <optional>
#include <vector>

#include <vtkSmartPointer.h>

#include "pvgrid/scene/vtk/CloudActor.h"

class vtkLookupTable;
class vtkProp;

namespace pvgrid {

/// The built props of one layer.
struct LayerProps {
  /// Actors to add to the renderer, in drawing order.
  std::vector<vtkSmartPointer<vtkProp>> props;
  /// The colouring a scalar bar should show; none for layers drawn in fixed colours.
  std::optional<ScalarColoring> coloring;
  /// World bounds of the drawn geometry.
  Aabb bounds;
  /// Items drawn (cells, arrows, lines, points, stops; depends on the layer).
  std::size_t items = 0;
};

/// A 256-entry (or `coloring.categories`-entry) lookup table of `coloring` over [min, max]:
/// entry i holds sampleColorMap(map, i / (entries - 1)).
vtkSmartPointer<vtkLookupTable> buildLookupTable(const ScalarColoring& coloring);

/// An axis-aligned box from VTK bounds (xmin, xmax, ymin, ymax, zmin, zmax); empty when invalid.
Aabb aabbFromBounds(const double bounds[6]);

}  // namespace pvgrid
