#pragma once
/// \file CellHistory.h
/// Which stops hit a cell and which crossed it, recomputed on demand from the stops' clouds
/// (the grid keeps no per-cell history). The rules are crisp integration's (RayCast.h): a Hit
/// beam within max_range hits the cell of its end point and crosses the DDA cells before it; a
/// longer beam is cut at max_range and only crosses; a no-return beam crosses the first
/// no_return_free_length metres. Only beams whose segment passes within one cell of the cell's
/// centre are cast exactly, so a query over a few million beams takes milliseconds.

#include <cstddef>
#include <vector>

#include "pvgrid/map/OccupancyOptions.h"
#include "pvgrid/map/VoxelKey.h"

namespace pvgrid {

struct Cloud;
struct Dataset;
struct Pose;

/// What one stop's sweep did to one cell.
struct StopCellEvidence {
  /// The stop index (position in the clouds given).
  int stop = 0;
  /// True when some beam of the stop ended in the cell (a hit; it wins over misses).
  bool hit = false;
  /// True when some beam of the stop crossed the cell (a miss candidate).
  bool crossed = false;
  /// Beams ending in the cell.
  std::size_t hit_beams = 0;
  /// Beams crossing the cell.
  std::size_t crossing_beams = 0;
};

/// The evidence of every stop for one cell.
struct CellHistory {
  /// The cell asked about.
  VoxelKey key;
  /// One entry per stop, in stop order.
  std::vector<StopCellEvidence> stops;
  /// Number of stops that hit the cell.
  std::size_t hitStops() const;
  /// Number of stops that crossed the cell.
  std::size_t crossingStops() const;
};

/// The history of cell `key` over stops whose clouds are given in the world frame (beam origins
/// included). Uses options.resolution, max_range and no_return_free_length.
CellHistory cellHistory(const std::vector<Cloud>& clouds_in_world, const VoxelKey& key,
                        const OccupancyOptions& options);

/// As above for stop k's cloud dataset.stopCloud(k) placed at poses[k] (poses.size() must equal
/// the number of stops, else InvalidArgument). Converting sweeps costs more than the query:
/// a caller answering many clicks keeps the world clouds and uses the overload above.
CellHistory cellHistory(const Dataset& dataset, const std::vector<Pose>& poses, const VoxelKey& key,
                        const OccupancyOptions& options);

}  // namespace pvgrid
