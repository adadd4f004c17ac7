// pvgrid render INPUT --out IMAGE.png [--view LIST] [--stop K] [--colormap NAME]
//               [--color-by height|intensity|range|stop] [--camera top|front|side|iso]
//               [--size WxH] [--background white|dark] [--point-size PX]
// Renders pictures of an input headlessly (OSMesa, no X server needed) into a PNG file.

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "Commands.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/DatasetReader.h"
#include "pvgrid/offscreen/OffscreenRender.h"
#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid::cli {
namespace {

/// Views `--view` knows; only those with available = true can be drawn today.
struct ViewInfo {
  const char* name;
  bool available;
  const char* needs;
};

constexpr ViewInfo kViews[] = {
    {"cloud", true, ""},
    {"voxels", false, "the voxel grid"},
    {"gradient", false, "the voxel grid and its gradient"},
    {"slice", false, "the voxel grid"},
    {"iso", false, "the voxel grid"},
    {"trajectory", false, "the registration history"},
};

std::string viewNames(bool available_only) {
  std::string names;
  for (const ViewInfo& v : kViews) {
    if (available_only && !v.available)
      continue;
    if (!names.empty())
      names += ", ";
    names += v.name;
  }
  return names;
}

/// Parses "cloud" or "cloud,voxels": every name must be a known, available view.
std::vector<std::string> parseViews(const std::string& text) {
  std::vector<std::string> views;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, comma - start);
    const ViewInfo* info = nullptr;
    for (const ViewInfo& v : kViews) {
      if (name == v.name)
        info = &v;
    }
    if (!info) {
      throw InvalidArgument("unknown view '" + name + "' in --view (valid: " + viewNames(false) +
                            ")");
    }
    if (!info->available) {
      throw InvalidArgument("view '" + name + "' is not available yet: it needs " + info->needs +
                            " (available now: " + viewNames(true) + ")");
    }
    views.push_back(name);
    start = comma + 1;
  }
  return views;
}

/// The merged world-frame cloud of the stops to draw, each placed by its odometry pose.
std::shared_ptr<Cloud> worldCloud(const Dataset& dataset, const std::vector<std::size_t>& stops,
                                  Progress& progress) {
  auto merged = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < stops.size(); ++i) {
    progress.update(static_cast<double>(i) / stops.size(), "converting sweeps");
    const std::size_t k = stops[i];
    merged->append(dataset.stopCloud(k).transformed(dataset.odometryPose(k)), static_cast<int>(k));
  }
  return merged;
}

int runRender(const ParsedArgs& args) {
  const std::string& input = args.positional.front();
  const auto out = args.value("out");
  if (!out || out->empty())
    throw InvalidArgument("pvgrid render needs --out IMAGE.png");

  // Check every option before the (possibly long) load.
  const std::vector<std::string> views = parseViews(args.value("view").value_or("cloud"));
  RenderOptions options;
  if (const auto size = args.value("size"))
    parseImageSize(*size, options.width, options.height);
  if (const auto bg = args.value("background"))
    options.background = parseBackground(*bg);
  CloudLayer layer;
  if (const auto map = args.value("colormap"))
    layer.color_map = parseColorMap(*map);
  const auto color_by = args.value("color-by");
  if (color_by)
    layer.color_by = parseColorBy(*color_by);
  if (const auto size = args.number("point-size")) {
    if (!(*size >= 1.0 && *size <= 50.0)) {
      throw InvalidArgument("--point-size must be in 1..50 pixels");
    }
    layer.point_size = *size;
  }
  const CameraPreset camera = parseCameraPreset(args.value("camera").value_or("iso"));
  const auto stop = args.integer("stop");

  TerminalProgress progress;
  const Dataset dataset = loadDataset(input, progress);
  if (dataset.stops.empty())
    throw InvalidArgument(input + " has no stops to render");
  std::vector<std::size_t> stops;
  if (stop) {
    if (*stop < 0 || static_cast<std::size_t>(*stop) >= dataset.stops.size()) {
      throw InvalidArgument("--stop " + std::to_string(*stop) + " is out of range: " + input +
                            " has " + std::to_string(dataset.stops.size()) + " stops (0.." +
                            std::to_string(dataset.stops.size() - 1) + ")");
    }
    stops.push_back(static_cast<std::size_t>(*stop));
  } else {
    for (std::size_t k = 0; k < dataset.stops.size(); ++k)
      stops.push_back(k);
  }
  // All stops of a multi-stop dataset are coloured by stop unless asked otherwise.
  if (!color_by && stops.size() > 1)
    layer.color_by = ColorBy::Stop;
  layer.cloud = worldCloud(dataset, stops, progress);
  progress.finish();

  std::vector<SceneSpec> viewports;
  for (const std::string& view : views) {
    SceneSpec scene;
    scene.camera = camera;
    scene.clouds.push_back(layer);
    scene.title = view + ": " +
                  (stop ? "stop " + std::to_string(*stop)
                        : std::to_string(stops.size()) + (stops.size() == 1 ? " stop" : " stops"));
    viewports.push_back(scene);
  }
  renderSideBySideToPng(viewports, options, *out);
  std::cout << "wrote " << *out << " (" << options.width << "x" << options.height << ", "
            << layer.cloud->hitCount() << " points, " << viewports.size()
            << (viewports.size() == 1 ? " view" : " views") << ")\n";
  return 0;
}

}  // namespace

Command renderCommand() {
  Command c;
  c.name = "render";
  c.summary = "render a picture of an input to a PNG file, headless (no display needed)";
  c.usage =
      "INPUT --out IMAGE.png [--view cloud] [--stop K] [--colormap NAME] [--color-by C] "
      "[--camera P] [--size WxH]";
  c.description =
      "INPUT is anything 'pvgrid info' reads. Without --stop every stop is drawn, placed by its\n"
      "odometry pose and coloured by stop; with --stop K only stop K (world frame, coloured by\n"
      "height). --view takes a comma list; several views are drawn side by side in one image.\n"
      "Available views: " +
      viewNames(true) + " (later: voxels, gradient, slice, iso, trajectory).\n" +
      "Colour maps: " + colorMapNameList() +
      ".\nRendering uses OSMesa (software OpenGL): it works without an X server and gives the "
      "same\npixels on every machine.";
  c.options = {{"out", "IMAGE.png", "the PNG file to write (required)"},
               {"view", "LIST", "comma list of views (default cloud)"},
               {"stop", "K", "draw only stop K (0-based)"},
               {"colormap", "NAME", "colour map (default viridis)"},
               {"color-by", "C", "height, intensity, range or stop"},
               {"camera", "P", "top, front, side or iso (default iso)"},
               {"size", "WxH", "image size in pixels (default 1280x720)"},
               {"background", "B", "white (default) or dark"},
               {"point-size", "PX", "point size in pixels (default 2)"}};
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runRender;
  return c;
}

}  // namespace pvgrid::cli
