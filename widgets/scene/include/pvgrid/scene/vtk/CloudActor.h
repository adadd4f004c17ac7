#pragma once
/// \file CloudActor.h
/// The point cloud builder: a CloudLayer as a VTK actor with per-point colours. VTK-facing
/// (internal to the scene library and the GUI): VTK types are only forward-declared here.

#include <string>

#include <vtkSmartPointer.h>

#include "pvgrid/scene/SceneSpec.h"

class vtkActor;

namespace pvgrid {

/// How a layer's scalar maps to colours: what the scalar bar shows.
struct ScalarColoring {
  /// The colour map.
  ColorMapName color_map = ColorMapName::Viridis;
  /// Scalar at the low end of the map.
  double min = 0.0;
  /// Scalar at the high end of the map (> min).
  double max = 1.0;
  /// Title of the scalar bar ("height [m]").
  std::string title;
  /// Number of discrete classes (stops); 0 for a continuous scalar.
  int categories = 0;
};

/// A built cloud: the actor and its colouring.
struct CloudActor {
  /// The actor: vertices of the Hit points, unlit, coloured directly by RGB point data
  /// ("colors", unsigned char) with the scalar itself as the point array named after ColorBy.
  vtkSmartPointer<vtkActor> actor;
  /// How the scalar was mapped.
  ScalarColoring coloring;
  /// Number of points drawn (the layer's Hit beams).
  std::size_t point_count = 0;
};

/// Builds the actor of `layer`. Throws InvalidArgument when the layer has no cloud, or when it
/// is coloured by intensity and the cloud has no intensities.
CloudActor buildCloudActor(const CloudLayer& layer);

/// The colour of scalar `value` under `coloring` (what buildCloudActor gives each point).
Rgb colorOf(const ScalarColoring& coloring, double value);

}  // namespace pvgrid
