#pragma once
/// \file Compose.h
/// Lays several SceneSpecs side by side in one render window and reads the result back.

#include <vector>

#include "pvgrid/scene/Image.h"
#include "pvgrid/scene/SceneSpec.h"

class vtkRenderWindow;

namespace pvgrid {

/// Sizes `window` to options.width x options.height, removes its renderers and adds one
/// renderer per spec, left to right in equal columns, each filled by SceneBuilder.
/// Throws InvalidArgument when `viewports` is empty.
void composeViewports(vtkRenderWindow& window, const std::vector<SceneSpec>& viewports,
                      const RenderOptions& options);

/// Renders `window` and reads its pixels back (top row first).
RgbImage captureImage(vtkRenderWindow& window);

}  // namespace pvgrid
