#include <algorithm>
#include <cmath>

#include <vtkActor.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTexture.h>

#include "pvgrid/Error.h"
#include "pvgrid/scene/vtk/MapActors.h"

namespace pvgrid {
namespace {

unsigned char toByte(double channel) {
  return static_cast<unsigned char>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

}  // namespace

vtkSmartPointer<vtkPolyData> buildSliceQuad(const SliceImage& slice) {
  const double s = slice.pixel_size;
  const Eigen::Vector3d corner = slice.origin - 0.5 * s * (slice.basis.u + slice.basis.v);
  const Eigen::Vector3d p1 = corner + slice.width * s * slice.basis.u;
  const Eigen::Vector3d p2 = corner + slice.height * s * slice.basis.v;
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(corner.x(), corner.y(), corner.z());
  plane->SetPoint1(p1.x(), p1.y(), p1.z());
  plane->SetPoint2(p2.x(), p2.y(), p2.z());
  plane->SetResolution(1, 1);
  plane->Update();
  auto quad = vtkSmartPointer<vtkPolyData>::New();
  quad->ShallowCopy(plane->GetOutput());
  return quad;
}

LayerProps buildSliceActors(const SliceLayer& layer) {
  if (!layer.slice)
    throw InvalidArgument("slice layer has no image");
  const SliceImage& slice = *layer.slice;
  LayerProps out;
  ScalarColoring coloring;
  coloring.color_map = layer.color_map;
  coloring.min = 0.0;
  coloring.max = 1.0;
  coloring.title = "p";
  out.coloring = coloring;
  if (slice.isEmpty())
    return out;

  // Texture: one RGBA texel per pixel, row j along v (texture t), column i along u (s).
  vtkNew<vtkImageData> texels;
  texels->SetDimensions(slice.width, slice.height, 1);
  texels->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* rgba = static_cast<unsigned char*>(texels->GetScalarPointer());
  const std::size_t n = static_cast<std::size_t>(slice.width) * slice.height;
  bool any_transparent = false;
  for (std::size_t k = 0; k < n; ++k) {
    unsigned char* t = rgba + 4 * k;
    if (slice.unknown[k]) {
      const Rgb& g = layer.unknown_color;
      t[0] = toByte(g.r);
      t[1] = toByte(g.g);
      t[2] = toByte(g.b);
      t[3] = layer.unknown_transparent ? 0 : 255;
      any_transparent = any_transparent || layer.unknown_transparent;
    } else {
      const Rgb c = sampleColorMap(layer.color_map, slice.probability[k]);
      t[0] = toByte(c.r);
      t[1] = toByte(c.g);
      t[2] = toByte(c.b);
      t[3] = 255;
    }
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(texels);
  texture->InterpolateOff();  // crisp pixels: one cell of the slice is one texel
  texture->RepeatOff();
  texture->EdgeClampOn();

  vtkSmartPointer<vtkPolyData> quad = buildSliceQuad(slice);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(quad);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->LightingOff();
  if (any_transparent)
    actor->ForceTranslucentOn();
  out.props.push_back(actor);
  out.bounds = aabbFromBounds(quad->GetBounds());
  out.items = n;
  return out;
}

}  // namespace pvgrid
