// pvgrid_render_bench [--cells N] [--frames F] [--size WxH] [--scene terrain|walls]
//                     [--p patches|random]: the fast voxel view (exposed faces
// merged per block, one vtkPolyData) against vtkGlyph3DMapper cubes, one per cell, in the same
// run on the same synthetic map (a noisy terrain or a maze of walls at 5 cm), rendered headless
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

#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/offscreen/OffscreenRenderWindow.h"
#include "pvgrid/scene/vtk/Camera.h"
#include "pvgrid/scene/vtk/MapActors.h"
#include "pvgrid/scene/vtk/SceneBuilder.h"
#include "pvgrid/scene/vtk/VoxelMesh.h"

using namespace pvgrid;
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

/// A noisy terrain: one occupied cell per column of a side x side patch, at a height of smooth
/// hills plus one-cell noise (deterministic), so both top faces and steps are drawn.
std::vector<VoxelKey> terrainCells(std::size_t cells) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(cells))));
  std::vector<VoxelKey> keys;
  keys.reserve(cells);
  std::uint32_t state = 12345u;
  for (int y = 0; y < side && keys.size() < cells; ++y) {
    for (int x = 0; x < side && keys.size() < cells; ++x) {
      state = state * 1664525u + 1013904223u;
      const double hills =
          12.0 * std::sin(x * 0.013) * std::cos(y * 0.017) + 6.0 * std::sin((x + y) * 0.031);
      const int noise = (state >> 28) == 0 ? 1 : 0;  // a one-cell bump on 1 in 16 columns
      keys.push_back({x, y, static_cast<std::int32_t>(std::lround(hills)) + noise});
    }
  }
  return keys;
}

/// A maze of walls one cell thick and 2 m high on a 2.5 m grid (an indoor map), until `cells`.
std::vector<VoxelKey> wallCells(std::size_t cells) {
  std::vector<VoxelKey> keys;
  keys.reserve(cells);
  constexpr int kHeight = 40;
  constexpr int kSpacing = 50;
  constexpr int kSide = 800;
  for (int line = 0; keys.size() < cells; ++line) {
    const bool along_x = line % 2 == 0;
    const int offset = (line / 2) * kSpacing;
    for (int t = 0; t < kSide && keys.size() < cells; ++t) {
      for (int z = 0; z < kHeight && keys.size() < cells; ++z) {
        const VoxelKey key = along_x ? VoxelKey{t, offset, z} : VoxelKey{offset, t, z};
        if (!along_x && t % kSpacing == 0)
          continue;  // the crossing cell belongs to the wall along x
        keys.push_back(key);
      }
    }
  }
  return keys;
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
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--cells"))
      cells = static_cast<std::size_t>(std::atoll(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--scene"))
      walls = !std::strcmp(argv[i + 1], "walls");
    else if (!std::strcmp(argv[i], "--p"))
      random_p = !std::strcmp(argv[i + 1], "random");
    else if (!std::strcmp(argv[i], "--size"))
      std::sscanf(argv[i + 1], "%dx%d", &width, &height);
  }

  OccupancyOptions options;
  options.resolution = 0.05;
  VoxelGrid grid(options);
  const std::vector<VoxelKey> keys = walls ? wallCells(cells) : terrainCells(cells);
  // p as crisp integration gives it (1, 2, 3 or 4+ hits: 0.7, 0.845, 0.927, 0.971 at the clamp),
  // in patches like a real scan's coverage ("patches"), or independently per cell ("random",
  // the worst case of the face merging).
  const double kHitP[4] = {0.7, 0.845, 0.927, 0.971};
  std::uint32_t noise = 777u;
  for (const VoxelKey& key : keys) {
    int hits = 0;
    if (random_p) {
      noise = noise * 1664525u + 1013904223u;
      hits = static_cast<int>(noise >> 30);
    } else {
      const double coverage = 0.5 + 0.5 * std::sin(key.x * 0.05) * std::cos(key.y * 0.04);
      hits = std::min(3, static_cast<int>(coverage * 6.0));
    }
    grid.setLogOdds(key, logOddsOf(kHitP[hits]));
  }

  // Geometry build of the fast view: median of 3.
  std::vector<double> builds;
  VoxelMeshStats stats;
  for (int i = 0; i < 3; ++i) {
    const Clock::time_point start = Clock::now();
    VoxelSelection selection;
    selection.merge = true;
    vtkSmartPointer<vtkPolyData> mesh = buildVoxelFaceMesh(grid, selection, &stats);
    builds.push_back(msSince(start));
  }

  VoxelLayer layer;
  std::shared_ptr<VoxelGrid> shared(&grid, [](VoxelGrid*) {});
  layer.grid = shared;
  const Clock::time_point actor_start = Clock::now();
  const LayerProps fast = buildVoxelActors(layer);
  const double actor_ms = msSince(actor_start);
  const Aabb bounds = fast.bounds;

  vtkSmartPointer<vtkRenderWindow> window = createOffscreenRenderWindow(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer->SetBackground(1, 1, 1);
  for (const auto& prop : fast.props)
    renderer->AddViewProp(prop);
  fitCamera(*renderer->GetActiveCamera(), CameraPreset::Iso, bounds,
            static_cast<double>(width) / height);
  renderer->ResetCameraClippingRange();
  const auto [fast_first, fast_frame] = timeFrames(*window, *renderer, frames);
  renderer->RemoveAllViewProps();

  // The same cells as vtkGlyph3DMapper cubes.
  vtkNew<vtkPoints> centres;
  centres->SetNumberOfPoints(static_cast<vtkIdType>(keys.size()));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Eigen::Vector3d c = grid.centerOf(keys[i]);
    centres->SetPoint(static_cast<vtkIdType>(i), c.x(), c.y(), c.z());
  }
  vtkNew<vtkPolyData> points;
  points->SetPoints(centres);
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(options.resolution);
  cube->SetYLength(options.resolution);
  cube->SetZLength(options.resolution);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(points);
  glyphs->SetSourceConnection(cube->GetOutputPort());
  glyphs->ScalingOff();
  glyphs->OrientOff();
  vtkNew<vtkActor> glyph_actor;
  glyph_actor->SetMapper(glyphs);
  glyph_actor->GetProperty()->SetColor(0.5, 0.7, 0.3);
  renderer->AddActor(glyph_actor);
  fitCamera(*renderer->GetActiveCamera(), CameraPreset::Iso, bounds,
            static_cast<double>(width) / height);
  renderer->ResetCameraClippingRange();
  const auto [glyph_first, glyph_frame] = timeFrames(*window, *renderer, std::max(1, frames / 2));

  std::printf(
      "{\"scene\": \"%s\", \"cells\": %zu, \"p\": \"%s\", \"faces\": %zu, \"quads\": %zu, "
      "\"points\": %zu, "
      "\"blocks\": %zu, \"width\": %d, "
      "\"height\": %d, \"renderer\": \"%s\", \"fast_build_ms\": %.1f, \"fast_actor_ms\": %.1f, "
      "\"fast_first_frame_ms\": %.1f, \"fast_frame_ms\": %.1f, \"glyph_first_frame_ms\": %.1f, "
      "\"glyph_frame_ms\": %.1f, \"speedup\": %.1f}\n",
      walls ? "walls" : "terrain", stats.cells, random_p ? "random" : "patches", stats.faces,
      stats.quads, stats.points, stats.blocks, width, height, offscreenRendererName().c_str(),
      median(builds), actor_ms, fast_first, fast_frame, glyph_first, glyph_frame,
      fast_frame > 0 ? glyph_frame / fast_frame : 0.0);
  return 0;
}
