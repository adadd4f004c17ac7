#include "pvgrid/scene/ExportFiles.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>

#include "pvgrid/Error.h"
#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/Histogram.h"
#include "pvgrid/io/PointCloudFile.h"
#include "pvgrid/map/MapFile.h"
#include "pvgrid/map/MapFiles.h"
#include "pvgrid/map/OctomapFile.h"

namespace pvgrid {

std::string fileSizeText(const std::string& path) {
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

std::string observedRangeText(const VoxelGrid& grid) {
  return observedRangeText(probabilityHistogram(grid, HistogramOptions{1}));
}

BuiltMesh buildExportMesh(const VoxelGrid& grid, const MeshRequest& request,
                          const std::string& path, Progress& progress) {
  BuiltMesh built;
  if (request.iso) {
    progress.update(0.0, "iso-surface");
    built.mesh = buildIsoSurfaceMesh(grid, *request.iso);
    std::ostringstream level;
    level << *request.iso;
    if (built.mesh.empty()) {
      throw InvalidArgument("the iso-surface p = " + level.str() +
                            " is empty: the map's observed p lie in " + observedRangeText(grid) +
                            "; nothing to write to '" + path + "'");
    }
    built.what = "iso-surface p = " + level.str() + ", " + std::to_string(built.mesh.faceCount()) +
                 " triangles";
  } else {
    progress.update(0.0, "cell faces");
    built.mesh = buildCellFaceMesh(grid, request.range, request.max_z);
    if (built.mesh.empty()) {
      throw InvalidArgument("no observed cell with " + describeRange(request.range) +
                            " (the map's p lie in " + observedRangeText(grid) +
                            "); nothing to write to '" + path + "'");
    }
    built.what = "cell faces of " + describeRange(request.range) + ", " +
                 std::to_string(built.mesh.faceCount()) + " quads";
  }
  return built;
}

std::string writeExportMesh(const BuiltMesh& built, const std::string& path,
                            const MeshExportOptions& options, Progress& progress) {
  const MeshFormat format = meshFormatOfPath(path);
  progress.update(0.5, "writing mesh");
  writeMesh(built.mesh, path, options);
  return "wrote " + path + " (" + meshFormatName(format) + " mesh, " + built.what + ", " +
         std::to_string(built.mesh.vertices.size()) + " vertices" +
         (meshFormatHasColors(format) ? "" : ", no colours") + ", " + fileSizeText(path) + ")";
}

std::string exportVolumeFile(const VoxelGrid& grid, const std::string& path, Progress& progress) {
  progress.update(0.0, "dense volume");
  const DenseVolume volume = exportObservedVolume(grid);
  progress.update(0.5, "writing volume");
  writeVolumeVti(volume, path);
  const Eigen::Vector3i& d = volume.lattice.dims;
  return "wrote " + path + " (VTK image " + std::to_string(d.x()) + "x" + std::to_string(d.y()) +
         "x" + std::to_string(d.z()) + ", " + std::to_string(volume.unknownCount()) +
         " unknown cells, " + fileSizeText(path) + ")";
}

std::string exportCloudFile(const Cloud& cloud, const std::string& path, const std::string& origin,
                            Progress& progress, std::optional<double> max_z) {
  Cloud below;
  if (max_z) {
    const bool intensity = cloud.intensities.size() == cloud.points.size();
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (cloud.kinds[i] == BeamKind::Hit && cloud.points[i].z() <= *max_z) {
        below.add(cloud.points[i], cloud.origins[i], BeamKind::Hit,
                  intensity ? cloud.intensities[i] : 0.0f, intensity);
      }
    }
  }
  const Cloud& written = max_z ? below : cloud;
  if (written.hitCount() == 0) {
    throw InvalidArgument(max_z && cloud.hitCount() > 0
                              ? "no point lies at or below the height cut; nothing to write to '" +
                                    path + "'"
                              : "the input has no points; nothing to write to '" + path + "'");
  }
  progress.update(1.0, "writing cloud");
  writePointCloud(path, written);
  return "wrote " + path + " (" + std::to_string(written.hitCount()) + " points of " + origin +
         (max_z ? ", below the hidden ceiling" : "") + ", " + fileSizeText(path) + ")";
}

std::string exportMapFile(const VoxelGrid& grid, const std::string& path, Progress& progress) {
  progress.update(0.0, "writing map");
  const std::string format = mapFormatOf(path);
  if (format == "pvg")
    saveMap(grid, path);
  else if (format == "bt")
    writeOctomapBt(grid, path);
  else if (format == "ot")
    writeOctomapOt(grid, path);
  else
    throw InvalidArgument("'" + path + "' must end in .pvg, .bt or .ot");
  const CellCounts counts = grid.counts();
  return "wrote " + path + " (" + std::to_string(counts.observed()) + " observed cells, " +
         std::to_string(counts.occupied) + " occupied, " + fileSizeText(path) + ")";
}

std::vector<VoxelKey> selectExportCells(const VoxelGrid& grid, const ProbabilityRange& range,
                                        const std::string& path, Progress& progress,
                                        std::optional<double> max_z) {
  progress.update(0.0, "selecting cells");
  std::vector<VoxelKey> cells = selectCells(grid, range, max_z);
  if (cells.empty()) {
    std::ostringstream cut;
    if (max_z)
      cut << " at or below the height cut " << *max_z << " m";
    throw InvalidArgument("no observed cell with " + describeRange(range) + cut.str() +
                          " (the map's p lie in " + observedRangeText(grid) +
                          "); nothing to write to '" + path + "'");
  }
  return cells;
}

std::string exportCellsFile(const VoxelGrid& grid, const std::vector<VoxelKey>& cells,
                            const ProbabilityRange& range, const std::string& path,
                            Progress& progress) {
  progress.update(0.5, "writing cells");
  writeCellsCsv(grid, cells, path);
  return "wrote " + path + " (" + std::to_string(cells.size()) + " cells with " +
         describeRange(range) + ", " + fileSizeText(path) + ")";
}

}  // namespace pvgrid
