// pvgrid_workbench_bench [--resolution M] [--cells N] [--frames F] [--size WxH]
//                        [--antialiasing on|off]: how responsive
// the workbench's views are, measured under an X server (xvfb-run: software OpenGL). Prints one
// JSON line. A benchmark, never a test.
//  - step_to_frame: the sample data registered at M metres, then the time from a step change
//    (WorkbenchSession::setCurrentStep) to both views of the side-by-side view drawn and
//    finished, over every step forwards and backwards, 3 rounds;
//  - orbit: a synthetic N-cell terrain opened as a map; frames of the map view while the camera
//    turns, in full detail and with the level of detail a mouse drag switches to.

#include <QApplication>
#include <QElapsedTimer>

#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <vector>

#include "SyntheticMaps.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/SceneSpec.h"
#include "pvgrid/widgets/OpenAction.h"
#include "pvgrid/widgets/SceneView.h"
#include "pvgrid/widgets/SideBySideView.h"
#include "pvgrid/widgets/ViewGraphics.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace pvgrid;
using namespace pvgrid::widgets;

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

double msOf(const QElapsedTimer& timer) {
  return static_cast<double>(timer.nsecsElapsed()) * 1e-6;
}

/// Frame times (ms) of `view` while its camera turns 2 degrees per frame.
std::vector<double> orbitFrames(SceneView& view, int frames) {
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    view.renderer()->GetActiveCamera()->Azimuth(2.0);
    QElapsedTimer timer;
    timer.start();
    view.render();
    view.renderer()->GetRenderWindow()->WaitForCompletion();
    times.push_back(msOf(timer));
  }
  return times;
}

}  // namespace

int main(int argc, char** argv) {
  double resolution = 0.05;
  std::size_t cells = 1000000;
  int frames = 10;
  int width = 1600;
  int height = 800;
  std::optional<bool> antialiasing;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--resolution"))
      resolution = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--cells"))
      cells = static_cast<std::size_t>(std::atoll(argv[i + 1]));
    else if (!std::strcmp(argv[i], "--frames"))
      frames = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--antialiasing"))
      antialiasing = !std::strcmp(argv[i + 1], "on");
    else if (!std::strcmp(argv[i], "--size"))
      std::sscanf(argv[i + 1], "%dx%d", &width, &height);
  }

  QApplication app(argc, argv);
  const ViewGraphics graphics = setupViewGraphics(antialiasing);
  WorkbenchSession session;
  RegistrationOptions options;
  options.occupancy.resolution = resolution;
  session.setRegistrationOptions(options);
  SideBySideView views(session);
  views.resize(width, height);
  views.show();
  QApplication::processEvents();

  // Step to frame on the sample data.
  QElapsedTimer registering;
  registering.start();
  const QString error = OpenAction::openBlocking(session, PVGRID_BENCH_SAMPLE_DIR);
  if (!error.isEmpty()) {
    std::fprintf(stderr, "pvgrid_workbench_bench: %s\n", error.toLocal8Bit().constData());
    return 1;
  }
  session.runner().waitForFinished();
  QApplication::processEvents();
  const double registration_s = msOf(registering) * 1e-3;
  std::vector<double> step_times;
  std::vector<double> paint_times;
  const int n = session.stepCount();
  for (int round = 0; round < 3; ++round) {
    for (int k = 0; k < 2 * n; ++k) {
      const int step = k < n ? k : 2 * n - 1 - k;
      if (step == session.currentStep())
        continue;
      QElapsedTimer timer;
      timer.start();
      session.setCurrentStep(step);  // both views rebuild and render, finished (SceneView)
      const double shown = msOf(timer);
      QApplication::processEvents();  // Qt paints the widgets
      step_times.push_back(msOf(timer));
      paint_times.push_back(msOf(timer) - shown);
    }
  }
  const std::size_t map_cells = session.mapAfter(n - 1)->counts().occupied;
  // Where a step's time goes once its layers are cached: the scenes' specs, showing them
  // (cache hits), and rendering alone; median over the steps.
  std::vector<double> spec_ms, show_cloud_ms, show_map_ms, render_ms;
  for (int k = 0; k < n; ++k) {
    QElapsedTimer timer;
    timer.start();
    const SceneSpec cloud_scene = views.cloudScene(k);
    const SceneSpec map_scene = views.mapScene(k);
    spec_ms.push_back(msOf(timer));
    timer.restart();
    views.cloudView().showScene(cloud_scene);
    show_cloud_ms.push_back(msOf(timer));
    timer.restart();
    views.mapView().showScene(map_scene);
    show_map_ms.push_back(msOf(timer));
    timer.restart();
    views.cloudView().render();
    views.mapView().render();
    render_ms.push_back(msOf(timer));
  }

  // Orbiting a big map, full detail and level of detail.
  auto map = std::make_shared<const VoxelGrid>(
      bench::syntheticMap(bench::SyntheticScene::Terrain, cells, false));
  QElapsedTimer opening;
  opening.start();
  session.setMap(map, "synthetic terrain");
  QApplication::processEvents();
  const double open_map_ms = msOf(opening);
  SceneView& view = views.mapView();
  const std::vector<double> full = orbitFrames(view, frames);
  view.beginInteraction();
  const bool coarse = view.showingCoarseDetail();
  const std::vector<double> lod = orbitFrames(view, frames);
  view.endInteraction();

  std::printf(
      "{\"bench\":\"workbench\",\"renderer\":\"%s\",\"multisamples\":%d,"
      "\"size\":\"%dx%d\",\"sample_resolution\":%.3f,"
      "\"registration_s\":%.1f,\"sample_occupied_cells\":%zu,"
      "\"step_to_frame_ms\":{\"median\":%.1f,\"max\":%.1f,\"paint\":%.1f,\"steps\":%zu},"
      "\"cached_step_ms\":{\"specs\":%.1f,\"show_cloud\":%.1f,\"show_map\":%.1f,"
      "\"render_both\":%.1f},"
      "\"orbit\":{\"cells\":%zu,\"open_ms\":%.0f,\"full_ms\":%.1f,\"lod_ms\":%.1f,"
      "\"lod_active\":%s,\"speedup\":%.2f}}\n",
      graphics.renderer.toLatin1().constData(), graphics.samples, width, height, resolution,
      registration_s, map_cells, median(step_times),
      step_times.empty() ? 0.0 : *std::max_element(step_times.begin(), step_times.end()),
      median(paint_times), step_times.size(), median(spec_ms), median(show_cloud_ms),
      median(show_map_ms), median(render_ms), map->counts().occupied, open_map_ms, median(full),
      median(lod), coarse ? "true" : "false", median(lod) > 0 ? median(full) / median(lod) : 0.0);
  return 0;
}
