#include "pvgrid/offscreen/OffscreenRender.h"

#include <vtkRenderWindow.h>

#include "pvgrid/offscreen/OffscreenRenderWindow.h"
#include "pvgrid/scene/vtk/Compose.h"

namespace pvgrid {

RgbImage renderImage(const std::vector<SceneSpec>& viewports, const RenderOptions& options) {
  vtkSmartPointer<vtkRenderWindow> window =
      createOffscreenRenderWindow(options.width, options.height);
  composeViewports(*window, viewports, options);
  return captureImage(*window);
}

void renderToPng(const SceneSpec& scene, const RenderOptions& options, const std::string& path) {
  writePng(renderImage({scene}, options), path);
}

void renderSideBySideToPng(const std::vector<SceneSpec>& viewports, const RenderOptions& options,
                           const std::string& path) {
  writePng(renderImage(viewports, options), path);
}

}  // namespace pvgrid
