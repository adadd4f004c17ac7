// pvgrid export INPUT [--mesh FILE [--iso P]] [--threshold P_MIN:P_MAX] [--volume FILE.vti]
//                     [--cloud FILE] [--map FILE] [--cells FILE.csv] [--resolution R]
//                     [--mode crisp|relaxed] [--colormap NAME]
// Writes an input's map (built on the fly from a dataset, or read from a map file) for other
// programs: surface meshes, the dense volume, the point cloud, map files and cell lists.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.h"
#include "InputMap.h"
#include "MapInput.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/io/AtomicFile.h"
#include "pvgrid/scene/Export.h"
#include "pvgrid/scene/ExportFiles.h"

namespace pvgrid::cli {
namespace {

/// Throws unless `path`'s extension is one of `valid` (lower case, with the dot).
void requireExtension(const std::string& option, const std::string& path,
                      const std::vector<std::string>& valid) {
  const std::string ext = lowerExtension(path);
  if (std::find(valid.begin(), valid.end(), ext) != valid.end())
    return;
  std::string list;
  for (const std::string& v : valid)
    list += (list.empty() ? "" : ", ") + v;
  throw InvalidArgument("unknown format '" + (ext.empty() ? std::string("(none)") : ext) + "' of " +
                        option + " '" + path + "' (valid: " + list + ")");
}

/// What to write, checked before the (possibly long) load.
struct ExportPlan {
  std::optional<std::string> mesh;
  std::optional<double> iso;
  ProbabilityRange range;
  std::optional<std::string> volume;
  std::optional<std::string> cloud;
  std::optional<std::string> map;
  std::optional<std::string> cells;
  double resolution = OccupancyOptions{}.resolution;
  OccupancyMode mode = OccupancyMode::Crisp;
  MeshExportOptions mesh_options;
  /// --clip-z: cells (centres) and points above this height are left out.
  std::optional<double> max_z;

  bool needsGrid() const { return mesh || volume || map || cells; }
};

ExportPlan planOf(const ParsedArgs& args) {
  const std::string& input = args.positional.front();
  ExportPlan plan;
  plan.mesh = args.value("mesh");
  plan.volume = args.value("volume");
  plan.cloud = args.value("cloud");
  plan.map = args.value("map");
  plan.cells = args.value("cells");
  if (!plan.mesh && !plan.volume && !plan.cloud && !plan.map && !plan.cells) {
    throw InvalidArgument(
        "pvgrid export needs at least one output: --mesh, --volume, --cloud, --map or --cells");
  }
  // Every output is checked before anything is written: a bad last name never leaves the
  // first files written (or replaced) and the rest missing.
  std::vector<std::pair<std::string, std::string>> outputs;
  for (const auto& [option, out] :
       std::initializer_list<std::pair<const char*, const std::optional<std::string>*>>{
           {"--mesh", &plan.mesh},
           {"--volume", &plan.volume},
           {"--cloud", &plan.cloud},
           {"--map", &plan.map},
           {"--cells", &plan.cells}}) {
    if (!*out)
      continue;
    if (out->value().empty())
      throw InvalidArgument(std::string(option) + ": the output file name is empty");
    for (const auto& [other_option, other] : outputs) {
      if (std::filesystem::absolute(other).lexically_normal() ==
          std::filesystem::absolute(out->value()).lexically_normal()) {
        throw InvalidArgument(other_option + " and " + option + " name the same file '" +
                              out->value() + "'");
      }
    }
    checkWritableFile(out->value());
    outputs.emplace_back(option, out->value());
  }
  if (plan.mesh)
    (void)meshFormatOfPath(*plan.mesh);
  if (plan.volume)
    requireExtension("--volume", *plan.volume, {".vti"});
  if (plan.cloud)
    requireExtension("--cloud", *plan.cloud, {".pcd", ".ply", ".xyz"});
  if (plan.map)
    (void)requireMapFormat(*plan.map, "--map");
  if (plan.cells)
    requireExtension("--cells", *plan.cells, {".csv"});

  plan.iso = args.number("iso");
  if (plan.iso) {
    if (!plan.mesh)
      throw InvalidArgument("--iso P needs --mesh FILE (it chooses the iso-surface as the mesh)");
    if (!(*plan.iso > 0.0 && *plan.iso < 1.0))
      throw InvalidArgument("--iso must lie strictly between 0 and 1");
  }
  if (const auto threshold = args.value("threshold")) {
    if (!plan.cells && !(plan.mesh && !plan.iso)) {
      throw InvalidArgument(
          "--threshold selects the cells of --cells and of a cell-face --mesh; neither is "
          "written");
    }
    plan.range = parseCellThreshold(*threshold);
  }
  if (const auto map = args.value("colormap"))
    plan.mesh_options.color_map = parseColorMap(*map);
  plan.max_z = args.number("clip-z");
  if (plan.max_z && !plan.cells && !(plan.mesh && !plan.iso) && !plan.cloud) {
    throw InvalidArgument(
        "--clip-z cuts the cells of --cells and of a cell-face --mesh and the points of --cloud; "
        "none is written");
  }

  const auto resolution = args.number("resolution");
  const auto mode = args.value("mode");
  if (isMapFile(input) && (resolution || mode)) {
    throw InvalidArgument("--resolution and --mode apply to datasets; '" + input +
                          "' is a map file with its own resolution and mode");
  }
  if (isMapFile(input) && plan.cloud) {
    throw InvalidArgument("--cloud needs a dataset or cloud input; '" + input +
                          "' is a map file and holds no points");
  }
  if (resolution) {
    if (!(*resolution >= 0.01 && *resolution <= 1.0))
      throw InvalidArgument("--resolution must be in 0.01..1 metres");
    plan.resolution = *resolution;
  }
  if (mode)
    plan.mode = parseOccupancyMode(*mode);
  return plan;
}

/// Every stop of `dataset` placed by its odometry pose, in the world frame.
Cloud mergedCloud(const Dataset& dataset, Progress& progress) {
  Cloud merged;
  const PoseSource poses = odometryPoseSource(dataset);
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    progress.update(static_cast<double>(k) / dataset.stops.size(), "placing stops");
    merged.append(worldCloud(dataset, k, poses, std::nullopt), static_cast<int>(k));
  }
  return merged;
}

int runExport(const ParsedArgs& args) {
  const std::string& input = args.positional.front();
  const ExportPlan plan = planOf(args);

  TerminalProgress progress;
  LoadedInput loaded = loadInputMap(input, plan.resolution, plan.mode, progress, plan.needsGrid());
  std::vector<std::string> lines;
  if (loaded.grid) {
    const VoxelGrid& grid = *loaded.grid;
    const CellCounts counts = grid.counts();
    std::ostringstream text;
    text << "map: " << grid.resolution() << " m, "
         << (grid.options().mode == OccupancyMode::Crisp ? "crisp" : "relaxed") << ", "
         << counts.observed() << " observed cells (" << counts.occupied << " occupied)";
    if (loaded.dataset)
      text << ", built from " << loaded.dataset->stops.size() << " stops";
    lines.push_back(text.str());
  }
  // Everything that can fail on the map's content is done before the first file is written.
  if (loaded.grid && loaded.grid->counts().observed() == 0 && (plan.volume || plan.map)) {
    throw InvalidArgument("the map of '" + input + "' has no observed cell; nothing to export");
  }
  // The same calls as the workbench's File > Export (pvgrid/scene/ExportFiles.h).
  std::vector<VoxelKey> cells;
  if (plan.cells)
    cells = selectExportCells(*loaded.grid, plan.range, *plan.cells, progress, plan.max_z);
  std::optional<BuiltMesh> mesh;
  if (plan.mesh) {
    mesh = buildExportMesh(*loaded.grid, MeshRequest{plan.range, plan.iso, plan.max_z}, *plan.mesh,
                           progress);
  }

  if (plan.map)
    lines.push_back(exportMapFile(*loaded.grid, *plan.map, progress));
  if (plan.cloud) {
    const Dataset& dataset = *loaded.dataset;
    lines.push_back(exportCloudFile(mergedCloud(dataset, progress), *plan.cloud,
                                    std::to_string(dataset.stops.size()) + " stops, world frame",
                                    progress, plan.max_z));
  }
  if (plan.volume)
    lines.push_back(exportVolumeFile(*loaded.grid, *plan.volume, progress));
  if (plan.cells)
    lines.push_back(exportCellsFile(*loaded.grid, cells, plan.range, *plan.cells, progress));
  if (mesh)
    lines.push_back(writeExportMesh(*mesh, *plan.mesh, plan.mesh_options, progress));
  progress.finish();
  for (const std::string& line : lines)
    std::cout << line << "\n";
  return 0;
}

}  // namespace

Command exportCommand() {
  Command c;
  c.name = "export";
  c.summary = "write an input's map as meshes, a ParaView volume, clouds, map files or cell lists";
  c.usage =
      "INPUT [--mesh FILE [--iso P]] [--threshold P_MIN:P_MAX] [--volume FILE.vti] "
      "[--cloud FILE] [--map FILE] [--cells FILE.csv] [--resolution R] [--mode crisp|relaxed] "
      "[--colormap NAME] [--clip-z MAX]";
  c.description =
      "INPUT is a map file (.pvg, .bt, .ot) or anything 'pvgrid info' reads; from a dataset the\n"
      "map is built first: crisp (or --mode relaxed) integration of every stop at its odometry\n"
      "pose, at --resolution (default 0.05 m). Several outputs may be written in one run; every\n"
      "file is written atomically.\n"
      "  --mesh: by extension .ply (binary, colour = viridis(p) as uchar red/green/blue and a\n"
      "    float property p), .stl (binary, no colours), .obj (no colours), .gltf (embedded\n"
      "    buffer) or .glb (COLOR_0 and _PROBABILITY; z up rotated to glTF's y up). Without\n"
      "    --iso the exposed faces of the cells selected by --threshold (quads), with --iso P\n"
      "    the iso-surface p = P of the dense probability field (unknown cells at 0.5).\n"
      "  --volume: VTK XML image for ParaView: origin = first cell centre, spacing = resolution,\n"
      "    point data 'p' (float, unknown cells at 0.5) and 'unknown' (1 = never observed).\n"
      "  --cloud: the input's points, every stop placed by its odometry pose (.pcd, .ply, .xyz).\n"
      "  --map: .pvg (everything), .bt (occupied/free only) or .ot (log-odds per leaf).\n"
      "  --cells: CSV 'x,y,z,p', one row per selected cell (centres in metres, 6 decimals),\n"
      "    ordered by z, then y, then x.\n"
      "--threshold selects observed cells with P_MIN <= p <= P_MAX; default 'occupied' (p > 0.5).";
  c.options = {{"mesh", "FILE", "surface mesh: .ply, .stl, .obj, .gltf or .glb"},
               {"iso", "P", "mesh the iso-surface p = P (0 < P < 1) instead of cell faces"},
               {"threshold", "P_MIN:P_MAX", "cells of --mesh and --cells (default occupied)"},
               {"volume", "FILE.vti", "dense probability volume for ParaView"},
               {"cloud", "FILE", "the points in the world frame: .pcd, .ply or .xyz"},
               {"map", "FILE", "map file: .pvg, .bt or .ot"},
               {"cells", "FILE.csv", "cell list x,y,z,p"},
               {"resolution", "R", "cell size in metres for datasets (default 0.05)"},
               {"mode", "M", "crisp (default) or relaxed integration for datasets"},
               {"colormap", "NAME", "vertex colours of PLY/glTF meshes (default viridis)"},
               {"clip-z", "MAX",
                "leave out cells (by centre) and points above MAX metres, as render --clip-z"}};
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runExport;
  return c;
}

}  // namespace pvgrid::cli
