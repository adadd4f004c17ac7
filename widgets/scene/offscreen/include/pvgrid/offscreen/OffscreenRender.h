#pragma once
/// \file OffscreenRender.h
/// Headless pictures of SceneSpecs (no VTK types): what `pvgrid render` and the golden-image
/// tests call. Renders through OSMesa; works with DISPLAY unset.

#include <string>
#include <vector>

#include "pvgrid/scene/Image.h"
#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid {

/// Renders `viewports` side by side (left to right, equal columns) into one image of
/// options.width x options.height. Throws InvalidArgument for an empty list or undrawable
/// layers, pvgrid::Error when no OSMesa context can be made.
RgbImage renderImage(const std::vector<SceneSpec>& viewports, const RenderOptions& options);

/// Renders one scene and writes it as a PNG file at `path`.
void renderToPng(const SceneSpec& scene, const RenderOptions& options, const std::string& path);

/// Renders several scenes side by side (for example the raw cloud left, the map right) and
/// writes one PNG file at `path`.
void renderSideBySideToPng(const std::vector<SceneSpec>& viewports, const RenderOptions& options,
                           const std::string& path);

}  // namespace pvgrid
