// pvgrid_render_bench [--cells N] [--frames F] [--size WxH] [--scene terrain|walls]
//                     [--p patches|random] [--map FILE] [--multisamples N]
//                     [--camera top|front|side|iso]: the fast voxel view
// (buildVoxelActors: exposed faces merged per block, one mesh per face direction) against
// vtkGlyph3DMapper cubes, one per occupied cell, in the same run on the same map (a synthetic one,
// a noisy terrain or a maze of walls at 5 cm, or the map FILE: .pvg, .bt or .ot), rendered headless
// through OSMesa. Prints one JSON line. A benchmark, never a test.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "SyntheticMaps.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/OccupancyOptions.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/offscreen/OffscreenRenderWindow.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

using namespace pvgrid;
using namespace pvgrid::bench;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

/// Renders `frames` frames (the camera turning by 1 degree each) after a first one; returns the
/// first frame's time and the median of the others, in milliseconds.
std::pair<double, double> timeFrames(vtkRenderWindow& window, vtkRenderer& renderer, int frames) {
  vtkNew<vtkUnsignedCharArray> pixels;
  const auto frame = [&] {
    const Clock::time_point start = Clock::now();
    window.Render();
    window.GetPixelData(0, 0, 0, 0, 1, pixels);  // waits for the frame
    return msSince(start);
  };
  const double first = frame();
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    renderer.GetActiveCamera()->Azimuth(1.0);
    times.push_back(frame());
  }
  return {first, median(times)};
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t cells = 1000000;
  int frames = 5;
  int width = 1280;
  int height = 720;
  bool random_p = false;
  bool walls = false;
  // No multisampling, as `pvgrid render` (Compose.cpp) and the workbench on software OpenGL
  // (ViewGraphics.cpp) draw; VTK's own default for a new window is 8.
  int multisamples = 0;
  CameraPreset preset = CameraPreset::Iso;
  std::string map_path;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--cells"))
      cells = static_cast<std::size_t>(std::atoll(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--scene"))
      walls = !std::strcmp(argv[i + 1], "walls");
    else if (!std::strcmp(argv[i], "--map"))
      map_path = argv[i + 1];
    else if (!std::strcmp(argv[i], "--p"))
      random_p = !std::strcmp(argv[i + 1], "random");
    else if (!std::strcmp(argv[i], "--size"))
      std::sscanf(argv[i + 1], "%dx%d", &width, &height);
    else if (!std::strcmp(argv[i], "--multisamples"))
      multisamples = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--camera"))
      preset = parseCameraPreset(argv[i + 1]);
  }

  const VoxelGrid grid =
      map_path.empty()
          ? syntheticMap(walls ? SyntheticScene::Walls : SyntheticScene::Terrain, cells, random_p)
          : readMapFile(map_path);

  // Geometry build of the fast view: median of 3.
  std::vector<double> builds;
  VoxelMeshStats stats;
  for (int i = 0; i < 3; ++i) {
    const Clock::time_point start = Clock::now();
    VoxelSelection selection;  // as buildVoxelActors selects an opaque layer's cells
    selection.merge = true;
    selection.merge_through_solid = true;
    selection.group_by_opening = true;
    const VoxelFaceMeshes meshes = buildVoxelFaceMeshes(grid, selection, &stats);
    builds.push_back(msSince(start));
  }

  VoxelLayer layer;
  std::shared_ptr<const VoxelGrid> shared(&grid, [](const VoxelGrid*) {});
  layer.grid = shared;
  const Clock::time_point actor_start = Clock::now();
  const LayerProps fast = buildVoxelActors(layer);
  const double actor_ms = msSince(actor_start);
  const Aabb bounds = fast.bounds;

  vtkSmartPointer<vtkRenderWindow> window = createOffscreenRenderWindow(width, height);
  window->SetMultiSamples(multisamples);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer->SetBackground(1, 1, 1);
  for (const auto& prop : fast.props)
    renderer->AddViewProp(prop);
  fitCamera(*renderer->GetActiveCamera(), preset, bounds, static_cast<double>(width) / height);
  renderer->ResetCameraClippingRange();
  const auto [fast_first, fast_frame] = timeFrames(*window, *renderer, frames);
  renderer->RemoveAllViewProps();

  // The same cells as vtkGlyph3DMapper cubes.
  vtkNew<vtkPoints> centres;
  const ProbabilityRange occupied;  // the fast view's selection
  grid.forEachCell([&](const VoxelKey& key, float log_odds) {
    if (!occupied.contains(probabilityOf(log_odds, grid.options().tau)))
      return;
    const Eigen::Vector3d c = grid.centerOf(key);
    centres->InsertNextPoint(c.x(), c.y(), c.z());
  });
  vtkNew<vtkPolyData> points;
  points->SetPoints(centres);
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(grid.resolution());
  cube->SetYLength(grid.resolution());
  cube->SetZLength(grid.resolution());
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(points);
  glyphs->SetSourceConnection(cube->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  vtkNew<vtkActor> glyph_actor;
  glyph_actor->SetMapper(glyphs);
  glyph_actor->GetProperty()->SetColor(0.5, 0.7, 0.3);
  renderer->AddActor(glyph_actor);
  fitCamera(*renderer->GetActiveCamera(), preset, bounds, static_cast<double>(width) / height);
  renderer->ResetCameraClippingRange();
  const auto [glyph_first, glyph_frame] = timeFrames(*window, *renderer, std::max(1, frames / 2));

  std::printf(
      "{\"scene\": \"%s\", \"cells\": %zu, \"p\": \"%s\", \"faces\": %zu, \"quads\": %zu, "
      "\"points\": %zu, "
      "\"blocks\": %zu, \"width\": %d, "
      "\"height\": %d, \"camera\": \"%s\", \"multisamples\": %d, \"renderer\": \"%s\", "
      "\"fast_build_ms\": %.1f, "
      "\"fast_actor_ms\": %.1f, "
      "\"fast_first_frame_ms\": %.1f, \"fast_frame_ms\": %.1f, \"glyph_first_frame_ms\": %.1f, "
      "\"glyph_frame_ms\": %.1f, \"speedup\": %.1f}\n",
      map_path.empty() ? (walls ? "walls" : "terrain") : map_path.c_str(), stats.cells,
      random_p ? "random" : "patches", stats.faces, stats.quads, stats.points, stats.blocks, width,
      height, cameraPresetName(preset), multisamples, offscreenRendererName().c_str(),
      median(builds), actor_ms, fast_first, fast_frame, glyph_first, glyph_frame,
      fast_frame > 0 ? glyph_frame / fast_frame : 0.0);
  return 0;
}
