// pvgrid render INPUT --out IMAGE.png [--view LIST] [--stop K] [--threshold P_MIN:P_MAX]
//               [--slice X,Y,Z:NX,NY,NZ] [--iso P] [--clip-z MAX] [--colormap NAME]
//               [--camera P] [--size WxH] [--resolution R] [--steps] [--side-by-side] ...
// Renders pictures of a dataset or a map file headlessly (OSMesa, no X server needed).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.h"
#include "MapInput.h"
#include "RenderInput.h"
#include "RenderViews.h"
#include "SessionArgs.h"
#include "SessionJson.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/offscreen/OffscreenRender.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/SceneSpec.h"

namespace pvgrid::cli {
namespace {

ViewOptions parseViewOptions(const ParsedArgs& args) {
  ViewOptions options;
  if (const auto map = args.value("colormap"))
    options.color_map = parseColorMap(*map);
  if (const auto color_by = args.value("color-by"))
    options.color_by = parseColorBy(*color_by);
  if (const auto size = args.number("point-size")) {
    if (!(*size >= 1.0 && *size <= 50.0))
      throw InvalidArgument("--point-size must be in 1..50 pixels");
    options.point_size = *size;
  }
  options.camera = parseCameraPreset(args.value("camera").value_or("iso"));
  if (const auto threshold = args.value("threshold"))
    options.threshold = parseCellThreshold(*threshold);
  if (const auto slice = args.value("slice"))
    options.slice = parseSlicePlane(*slice);
  if (const auto iso = args.number("iso")) {
    if (!(*iso > 0.0 && *iso < 1.0))
      throw InvalidArgument("--iso must lie strictly between 0 and 1");
    options.iso_p = *iso;
  }
  if (const auto clip = args.number("clip-z")) {
    if (!std::isfinite(*clip))
      throw InvalidArgument("--clip-z must be a finite height in metres");
    options.clip_z = *clip;
  }
  if (const auto scale = args.number("sigma-scale")) {
    if (!(*scale > 0.0 && *scale <= 100.0))
      throw InvalidArgument("--sigma-scale must be in (0, 100]");
    options.sigma_scale = *scale;
  }
  return options;
}

/// The file name of step k's image in a --steps folder: step_000.png, step_001.png, ...
std::string stepImageName(int k) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%03d.png", k);
  return name;
}

std::string stopsText(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " stop" : " stops");
}

/// The viewports of one picture: the raw cloud of `side_stop` first when asked, then the views.
std::vector<SceneSpec> viewports(const std::vector<ViewInfo>& views, const ViewData& data,
                                 const ViewOptions& options, std::optional<std::size_t> side_stop) {
  std::vector<SceneSpec> scenes;
  if (side_stop) {
    ViewData side = data;
    side.stops = {*side_stop};
    side.subject = "stop " + std::to_string(*side_stop);
    scenes.push_back(buildViewScene(allViews().front(), side, options));
  }
  for (const ViewInfo& view : views)
    scenes.push_back(buildViewScene(view, data, options));
  return scenes;
}

int runRender(const ParsedArgs& args) {
  const std::string& input_path = args.positional.front();
  const auto out = args.value("out");
  if (!out || out->empty())
    throw InvalidArgument("pvgrid render needs --out IMAGE.png (with --steps: --out DIR)");

  // Check every option before the (possibly long) load.
  const bool steps = args.has("steps");
  if (!steps) {
    // Only PNG is written: any other name (a map, a .jpg) would get PNG bytes under it.
    if (lowerExtension(*out) != ".png")
      throw InvalidArgument("--out: expected an image name ending in .png, found '" + *out + "'");
    checkWritableFile(*out);
  } else if (std::filesystem::exists(*out) && !std::filesystem::is_directory(*out)) {
    throw InvalidArgument("--out with --steps: expected a folder, found the file '" + *out + "'");
  } else if (const std::string ext = lowerExtension(*out);
             ext == ".png" || ext == ".jpg" || ext == ".jpeg") {
    throw InvalidArgument(
        "--out with --steps names a folder for step_000.png, step_001.png, ...; '" + *out +
        "' looks like an image file");
  }
  const bool side_by_side = args.has("side-by-side");
  const auto view_text = args.value("view");
  RenderOptions render;
  if (const auto size = args.value("size"))
    parseImageSize(*size, render.width, render.height);
  if (const auto bg = args.value("background"))
    render.background = parseBackground(*bg);
  ViewOptions options = parseViewOptions(args);
  StepSource source;
  source.occupancy.resolution = args.number("resolution").value_or(0.05);
  source.filter = args.value("filter");
  // At odometry poses the map is crisp (OctoMap's rule); registered, relaxed with the posterior's
  // uncertainty, as the workbench and `pvgrid build --filter` build it.
  source.occupancy.mode = source.filter ? OccupancyMode::Relaxed : OccupancyMode::Crisp;
  source.occupancy.validate();
  if (source.filter) {
    source.session = registrationOptionsOf(*source.filter, source.occupancy);  // names fail now
    applySessionArgs(args, source.session);
  } else {
    refuseSessionArgs(args);
  }
  const auto stop = args.integer("stop");

  TerminalProgress progress;
  const RenderInput input = loadRenderInput(input_path, progress);
  const bool map_file = !input.dataset;
  std::vector<ViewInfo> views;
  if (view_text) {
    views = parseViews(*view_text);
  } else {
    views = parseViews(map_file || steps || side_by_side ? "voxels" : "cloud");
  }
  bool need_map = false;
  bool draws_cloud = side_by_side;
  for (const ViewInfo& v : views) {
    need_map = need_map || v.needs_map;
    draws_cloud = draws_cloud || std::string(v.name) == "cloud";
  }
  for (const char* option : {"color-by", "point-size"}) {
    if (args.has(option) && !draws_cloud) {
      throw InvalidArgument(std::string("--") + option +
                            " applies to the raw cloud (--view cloud or --side-by-side), which "
                            "this picture does not draw");
    }
  }

  ViewData data;
  data.input = input_path;
  if (map_file) {
    if (steps)
      throw InvalidArgument("--steps needs a dataset (the map after each step), but " + input_path +
                            " is a map file");
    if (side_by_side)
      throw InvalidArgument("--side-by-side needs the sweeps of a dataset, but " + input_path +
                            " is a map file without them");
    if (stop)
      throw InvalidArgument("--stop needs a dataset, but " + input_path + " is a map file");
    if (args.has("resolution")) {
      throw InvalidArgument("--resolution applies to datasets; " + input_path +
                            " is a map file with its own resolution");
    }
    if (source.filter)
      throw InvalidArgument("--filter needs the sweeps of a dataset, but " + input_path +
                            " is a map file without them");
    data.map = input.map_file;
    data.subject = std::filesystem::path(input_path).filename().string();
    for (const ViewInfo& v : views) {
      if (v.needs_sweeps)
        buildViewScene(v, data, options);  // throws: the view needs sweeps
    }
    const std::vector<SceneSpec> scenes = viewports(views, data, options, std::nullopt);
    progress.finish();
    renderSideBySideToPng(scenes, render, *out);
    std::cout << "wrote " << *out << " (" << render.width << "x" << render.height << ", "
              << scenes.size() << (scenes.size() == 1 ? " view" : " views") << ")\n";
    return 0;
  }

  const Dataset& dataset = *input.dataset;
  const auto step_to = [&](int k, StepState& state) {
    advanceToStep(input.dataset, k, source, state, progress);
    data.map = state.map;
    data.poses = state.poses;
    data.step = k;
    if (state.session)
      data.trajectory =
          std::make_shared<std::vector<TrajectoryStop>>(trajectoryOf(dataset, state, k));
  };
  data.dataset = &dataset;
  const std::size_t n = dataset.stops.size();
  if (stop && (*stop < 0 || static_cast<std::size_t>(*stop) >= n)) {
    throw InvalidArgument("--stop " + std::to_string(*stop) + " is out of range: " + input_path +
                          " has " + stopsText(n) + " (0.." + std::to_string(n - 1) + ")");
  }
  const int last = stop ? static_cast<int>(*stop) : static_cast<int>(n) - 1;
  StepState state;

  if (steps) {
    // Clouds coloured by height (each image's cloud is one stop's) share one scale over the
    // images.
    bool cloud_view = side_by_side;
    for (const ViewInfo& v : views)
      cloud_view = cloud_view || std::string(v.name) == "cloud";
    if (cloud_view && options.color_by.value_or(ColorBy::Height) == ColorBy::Height)
      options.height_range = stopsHeightRange(dataset, last, options.clip_z);
    std::error_code ec;
    std::filesystem::create_directories(*out, ec);
    if (!std::filesystem::is_directory(*out))
      throw FileError(*out, "create folder", ec.message());
    // The images are written as one set: a failure at any step leaves the folder as it was.
    AtomicFileSet images;
    std::ostringstream written;  // printed once every image is in place
    for (int k = 0; k <= last; ++k)
      checkWritableFile((std::filesystem::path(*out) / stepImageName(k)).string());
    for (int k = 0; k <= last; ++k) {
      step_to(k, state);
      data.stops = {static_cast<std::size_t>(k)};
      data.subject = "step " + std::to_string(k);
      const std::vector<SceneSpec> scenes = viewports(
          views, data, options,
          side_by_side ? std::optional<std::size_t>(static_cast<std::size_t>(k)) : std::nullopt);
      const std::string path = (std::filesystem::path(*out) / stepImageName(k)).string();
      images.stageByPath(path, [&](const std::string& temporary) {
        renderSideBySideToPng(scenes, render, temporary);
      });
      progress.finish();
      written << "wrote " << path << " (" << render.width << "x" << render.height << ", "
              << scenes.size() << (scenes.size() == 1 ? " view" : " views") << ")\n";
    }
    images.commit();
    std::cout << written.str();
    // Images of later steps from an earlier run stay (they are not pvgrid's to delete): say so.
    int stale = 0;
    while (std::filesystem::exists(std::filesystem::path(*out) / stepImageName(last + 1 + stale)))
      ++stale;
    if (stale > 0) {
      std::cout << "note: " << *out << " also holds " << stale
                << (stale == 1 ? " image" : " images") << " of later steps (from "
                << stepImageName(last + 1) << ") from an earlier run\n";
    }
    return 0;
  }

  if (need_map || source.filter) {
    step_to(last, state);
  } else {
    const PoseSource poses = odometryPoseSource(dataset);
    for (std::size_t k = 0; k < n; ++k)
      data.poses.push_back(poses(k));
  }
  if (stop) {
    data.stops = {static_cast<std::size_t>(*stop)};
    data.subject = "stop " + std::to_string(*stop);
  } else {
    for (std::size_t k = 0; k < n; ++k)
      data.stops.push_back(k);
    data.subject = stopsText(n);
  }
  const std::vector<SceneSpec> scenes = viewports(
      views, data, options,
      side_by_side ? std::optional<std::size_t>(static_cast<std::size_t>(last)) : std::nullopt);
  progress.finish();
  renderSideBySideToPng(scenes, render, *out);
  std::cout << "wrote " << *out << " (" << render.width << "x" << render.height << ", "
            << scenes.size() << (scenes.size() == 1 ? " view" : " views") << ")\n";
  return 0;
}

}  // namespace

Command renderCommand() {
  Command c;
  c.name = "render";
  c.summary = "render pictures of a dataset or a map file to PNG files, headless";
  c.usage =
      "INPUT --out IMAGE.png [--view LIST] [--stop K] [--threshold P_MIN:P_MAX] "
      "[--slice X,Y,Z:NX,NY,NZ] [--iso P] [--clip-z MAX] [--camera P] [--size WxH] "
      "[--steps] [--side-by-side] [--resolution R] [--colormap NAME] [--color-by C] "
      "[--background B] [--point-size PX] [--sigma-scale S] "
      "[--filter rbf|brf|odometry|matching [matcher and filter options]]";
  c.description =
      "INPUT is a dataset (anything 'pvgrid info' reads; the map is built on the fly from\n"
      "stops 0..K at their odometry poses, crisp, at --resolution; with --filter F each stop\n"
      "is registered by the registration session as the workbench does, the map relaxed, and\n"
      "the trajectory view shows each step's prior, measurement and posterior) or a map file\n"
      "(.pvg, .bt, .ot). --view takes a comma list, drawn side by side: " +
      viewNameList() +
      ".\ncloud and trajectory need the sweeps of a dataset. With --steps, --out is a folder\n"
      "and one image per registration step k is written (step_000.png, ...): the map after\n"
      "step k. --side-by-side puts the raw cloud of the stop left of the views.\n"
      "Colour maps: " +
      colorMapNameList() +
      ".\nRendering uses OSMesa (software OpenGL): no X server needed, the same pixels on every\n"
      "machine.";
  c.options = {{"out", "PATH", "the PNG file to write (with --steps: a folder; required)"},
               {"view", "LIST", "comma list of views (default cloud; voxels for map files)"},
               {"stop", "K", "draw stop K; the map holds stops 0..K (default: all)"},
               {"threshold", "P_MIN:P_MAX", "cells drawn by voxels (default occupied, (0.5, 1])"},
               {"slice", "X,Y,Z:NX,NY,NZ", "slice plane: point and normal (default z, centre)"},
               {"iso", "P", "iso value of the iso view (default 0.6)"},
               {"clip-z", "MAX", "hide everything above this height (metres), e.g. a ceiling"},
               {"resolution", "R", "cell size of maps built from datasets (default 0.05 m)"},
               {"filter", "F", "register the stops: rbf, brf, odometry or matching"},
               {"sigma-scale", "S", "ellipsoids of the trajectory view at S sigma (default 1)"},
               {"steps", "", "one image per registration step into the --out folder"},
               {"side-by-side", "", "the raw cloud of the stop beside the views"},
               {"colormap", "NAME", "colour map (default viridis)"},
               {"color-by", "C", "cloud colouring: height, intensity, range or stop"},
               {"camera", "P", "top, front, side or iso (default iso)"},
               {"size", "WxH", "image size in pixels (default 1280x720)"},
               {"background", "B", "white (default) or dark"},
               {"point-size", "PX", "point size in pixels (default 2)"}};
  for (OptionSpec& o : sessionOptionSpecs())  // with --filter
    c.options.push_back(std::move(o));
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runRender;
  return c;
}

}  // namespace pvgrid::cli
