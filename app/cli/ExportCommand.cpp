// pvgrid export INPUT [--mesh FILE [--iso P]] [--threshold P_MIN:P_MAX] [--volume FILE.vti]
//                     [--cloud FILE] [--map FILE] [--cells FILE.csv] [--resolution R]
//                     [--mode crisp|relaxed] [--colormap NAME]
// Writes an input's map (built on the fly from a dataset, or read from a map file) for other
// programs: surface meshes, the dense volume, the point cloud, map files and cell lists.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "Commands.h"
#include "InputMap.h"
#include "MapInput.h"
#include "TerminalProgress.h"
#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/io/PointCloudFile.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/OctomapFile.h"
#include "pvgrid/scene/Export.h"

namespace pvgrid::cli {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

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

/// "1.2 MB", "345 kB", "512 B".
std::string sizeText(const std::string& path) {
  std::error_code ec;
  const double bytes = static_cast<double>(std::filesystem::file_size(path, ec));
  if (ec)
    return "? B";
  std::ostringstream text;
  text.precision(3);
  if (bytes >= 1e6)
    text << bytes / 1e6 << " MB";
  else if (bytes >= 1e3)
    text << bytes / 1e3 << " kB";
  else
    text << bytes << " B";
  return text.str();
}

/// The smallest and largest p of the observed cells ("[0.12, 0.97]"), for messages.
std::string observedRangeText(const VoxelGrid& grid) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const double tau = grid.options().tau;
  grid.forEachCell([&](const VoxelKey&, float l) {
    const double p = probabilityOf(l, tau);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  });
  if (lo > hi)
    return "none (no observed cell)";
  std::ostringstream text;
  text << "[" << lo << ", " << hi << "]";
  return text.str();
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
  for (const auto* out : {&plan.mesh, &plan.volume, &plan.cloud, &plan.map, &plan.cells}) {
    if (*out && out->value().empty())
      throw InvalidArgument("an output file name is empty");
  }
  if (plan.mesh)
    (void)meshFormatOfPath(*plan.mesh);
  if (plan.volume)
    requireExtension("--volume", *plan.volume, {".vti"});
  if (plan.cloud)
    requireExtension("--cloud", *plan.cloud, {".pcd", ".ply", ".xyz"});
  if (plan.map)
    (void)mapFormatOf(*plan.map, "--map");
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

/// A mesh ready to write and how it was made, for the summary line.
struct BuiltMesh {
  SurfaceMesh mesh;
  std::string what;
};

/// The mesh of --mesh: the iso-surface (--iso) or the faces of the --threshold cells.
/// Throws InvalidArgument when it is empty.
BuiltMesh buildMesh(const VoxelGrid& grid, const ExportPlan& plan, Progress& progress) {
  const std::string& path = *plan.mesh;
  BuiltMesh built;
  if (plan.iso) {
    progress.update(0.0, "iso-surface");
    built.mesh = buildIsoSurfaceMesh(grid, *plan.iso);
    std::ostringstream level;
    level << *plan.iso;
    if (built.mesh.empty()) {
      throw InvalidArgument("the iso-surface p = " + level.str() +
                            " is empty: the map's observed p lie in " + observedRangeText(grid) +
                            "; nothing to write to '" + path + "'");
    }
    built.what = "iso-surface p = " + level.str() + ", " + std::to_string(built.mesh.faceCount()) +
                 " triangles";
  } else {
    progress.update(0.0, "cell faces");
    built.mesh = buildCellFaceMesh(grid, plan.range);
    if (built.mesh.empty()) {
      throw InvalidArgument("no observed cell with " + describeRange(plan.range) +
                            " (the map's p lie in " + observedRangeText(grid) +
                            "); nothing to write to '" + path + "'");
    }
    built.what = "cell faces of " + describeRange(plan.range) + ", " +
                 std::to_string(built.mesh.faceCount()) + " quads";
  }
  return built;
}

void writeBuiltMesh(const BuiltMesh& built, const ExportPlan& plan, Progress& progress,
                    std::vector<std::string>& lines) {
  const std::string& path = *plan.mesh;
  const MeshFormat format = meshFormatOfPath(path);
  progress.update(0.5, "writing mesh");
  writeMesh(built.mesh, path, plan.mesh_options);
  lines.push_back("wrote " + path + " (" + meshFormatName(format) + " mesh, " + built.what + ", " +
                  std::to_string(built.mesh.vertices.size()) + " vertices" +
                  (meshFormatHasColors(format) ? "" : ", no colours") + ", " + sizeText(path) +
                  ")");
}

void exportVolume(const VoxelGrid& grid, const std::string& path, Progress& progress,
                  std::vector<std::string>& lines) {
  progress.update(0.0, "dense volume");
  const DenseVolume volume = exportObservedVolume(grid);
  progress.update(0.5, "writing volume");
  writeVolumeVti(volume, path);
  const Eigen::Vector3i& d = volume.lattice.dims;
  lines.push_back("wrote " + path + " (VTK image " + std::to_string(d.x()) + "x" +
                  std::to_string(d.y()) + "x" + std::to_string(d.z()) + ", " +
                  std::to_string(volume.unknownCount()) + " unknown cells, " + sizeText(path) +
                  ")");
}

void exportCloud(const Dataset& dataset, const std::string& path, Progress& progress,
                 std::vector<std::string>& lines) {
  Cloud merged;
  const PoseSource poses = odometryPoseSource(dataset);
  for (std::size_t k = 0; k < dataset.stops.size(); ++k) {
    progress.update(static_cast<double>(k) / dataset.stops.size(), "placing stops");
    merged.append(worldCloud(dataset, k, poses, std::nullopt), static_cast<int>(k));
  }
  if (merged.hitCount() == 0)
    throw InvalidArgument("the input has no points; nothing to write to '" + path + "'");
  progress.update(1.0, "writing cloud");
  writePointCloud(path, merged);
  lines.push_back("wrote " + path + " (" + std::to_string(merged.hitCount()) + " points of " +
                  std::to_string(dataset.stops.size()) + " stops, world frame, " + sizeText(path) +
                  ")");
}

void exportMap(const VoxelGrid& grid, const std::string& path, Progress& progress,
               std::vector<std::string>& lines) {
  progress.update(0.0, "writing map");
  const std::string format = mapFormatOf(path, "--map");
  if (format == "pvg")
    saveMap(grid, path);
  else if (format == "bt")
    writeOctomapBt(grid, path);
  else
    writeOctomapOt(grid, path);
  const CellCounts counts = grid.counts();
  lines.push_back("wrote " + path + " (" + std::to_string(counts.observed()) + " observed cells, " +
                  std::to_string(counts.occupied) + " occupied, " + sizeText(path) + ")");
}

/// The cells of --cells; throws InvalidArgument when none is selected.
std::vector<VoxelKey> selectCellsFor(const VoxelGrid& grid, const ExportPlan& plan,
                                     Progress& progress) {
  progress.update(0.0, "selecting cells");
  std::vector<VoxelKey> cells = selectCells(grid, plan.range);
  if (cells.empty()) {
    throw InvalidArgument("no observed cell with " + describeRange(plan.range) +
                          " (the map's p lie in " + observedRangeText(grid) +
                          "); nothing to write to '" + *plan.cells + "'");
  }
  return cells;
}

void exportCells(const VoxelGrid& grid, const std::vector<VoxelKey>& cells, const ExportPlan& plan,
                 Progress& progress, std::vector<std::string>& lines) {
  const std::string& path = *plan.cells;
  progress.update(0.5, "writing cells");
  writeCellsCsv(grid, cells, path);
  lines.push_back("wrote " + path + " (" + std::to_string(cells.size()) + " cells with " +
                  describeRange(plan.range) + ", " + sizeText(path) + ")");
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
  std::vector<VoxelKey> cells;
  if (plan.cells)
    cells = selectCellsFor(*loaded.grid, plan, progress);
  std::optional<BuiltMesh> mesh;
  if (plan.mesh)
    mesh = buildMesh(*loaded.grid, plan, progress);

  if (plan.map)
    exportMap(*loaded.grid, *plan.map, progress, lines);
  if (plan.cloud)
    exportCloud(*loaded.dataset, *plan.cloud, progress, lines);
  if (plan.volume)
    exportVolume(*loaded.grid, *plan.volume, progress, lines);
  if (plan.cells)
    exportCells(*loaded.grid, cells, plan, progress, lines);
  if (mesh)
    writeBuiltMesh(*mesh, plan, progress, lines);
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
      "[--cloud FILE] [--map FILE] [--cells FILE.csv] [--resolution R] [--mode crisp|relaxed]";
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
               {"colormap", "NAME", "vertex colours of PLY/glTF meshes (default viridis)"}};
  c.min_positional = 1;
  c.max_positional = 1;
  c.run = runExport;
  return c;
}

}  // namespace pvgrid::cli
