#include "pvgrid/scene/vtk/Compose.h"

#include <algorithm>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"

namespace pvgrid {

void composeViewports(vtkRenderWindow& window, const std::vector<SceneSpec>& viewports,
                      const RenderOptions& options) {
  if (viewports.empty())
    throw InvalidArgument("nothing to render: no viewport");
  window.SetSize(options.width, options.height);
  window.SetMultiSamples(0);  // no multisampling: the same pixels everywhere
  vtkRendererCollection* renderers = window.GetRenderers();
  while (renderers->GetNumberOfItems() > 0) {
    window.RemoveRenderer(vtkRenderer::SafeDownCast(renderers->GetItemAsObject(0)));
  }
  const SceneBuilder builder(options);
  const int n = static_cast<int>(viewports.size());
  for (int i = 0; i < n; ++i) {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetViewport(static_cast<double>(i) / n, 0.0, static_cast<double>(i + 1) / n, 1.0);
    const int column_width = options.width * (i + 1) / n - options.width * i / n;
    builder.populate(*renderer, viewports[static_cast<std::size_t>(i)], column_width,
                     options.height);
    window.AddRenderer(renderer);
  }
}

RgbImage captureImage(vtkRenderWindow& window) {
  window.Render();
  const int* size = window.GetSize();
  RgbImage image;
  image.width = size[0];
  image.height = size[1];
  vtkNew<vtkUnsignedCharArray> data;
  // Front buffer after Render(): the finished frame. Rows come bottom row first.
  window.GetPixelData(0, 0, image.width - 1, image.height - 1, 1, data);
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  const unsigned char* src = data->GetPointer(0);
  const std::size_t row = static_cast<std::size_t>(image.width) * 3;
  for (int y = 0; y < image.height; ++y) {
    std::copy(src + static_cast<std::size_t>(image.height - 1 - y) * row,
              src + static_cast<std::size_t>(image.height - y) * row,
              image.pixels.begin() + static_cast<std::ptrdiff_t>(y * row));
  }
  return image;
}

}  // namespace pvgrid
