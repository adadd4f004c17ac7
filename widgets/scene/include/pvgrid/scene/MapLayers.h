#pragma once
/// \file MapLayers.h
/// The layers of a picture drawn from a voxel grid and its analysis (no VTK types): the voxels
/// themselves, gradient arrows, streamlines, a path preview, a slice and an iso-surface. The data
/// is shared (shared_ptr to const), never copied by the builders.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pvgrid/analysis/DenseVolume.h"
#include "pvgrid/analysis/GradientArrows.h"
#include "pvgrid/analysis/PathPreview.h"
#include "pvgrid/analysis/Slice.h"
#include "pvgrid/analysis/Streamline.h"
#include "pvgrid/map/VoxelGrid.h"
#include "pvgrid/scene/ColorMap.h"

namespace pvgrid {

/// A range of probabilities selecting cells: [min, max], or (min, max] when min_exclusive.
struct ProbabilityRange {
  /// Lower end.
  double min = 0.5;
  /// Upper end (inclusive).
  double max = 1.0;
  /// Leave min itself out: the default (0.5, 1] is "occupied" (p above the 0.5 threshold).
  bool min_exclusive = true;

  /// True when p lies in the range.
  bool contains(double p) const { return (min_exclusive ? p > min : p >= min) && p <= max; }
  /// The same range (every field equal).
  bool operator==(const ProbabilityRange& other) const {
    return min == other.min && max == other.max && min_exclusive == other.min_exclusive;
  }
  /// Not operator==.
  bool operator!=(const ProbabilityRange& other) const { return !(*this == other); }
};

/// Voxels of a grid as the exposed faces of the selected cells, coloured by probability.
struct VoxelLayer {
  /// The grid; shared, never copied.
  std::shared_ptr<const VoxelGrid> grid;
  /// Cells drawn (default: occupied).
  ProbabilityRange range;
  /// Colour map over [range.min, range.max].
  ColorMapName color_map = ColorMapName::Viridis;
  /// Cells with centre z above this are hidden (metres; "max height"); none = all.
  std::optional<double> max_z;
  /// Opacity of the selected cells (1 = opaque).
  double opacity = 1.0;
  /// Also draw the free cells (observed, p <= 0.5) as a translucent light-blue hull.
  bool show_free = false;
  /// Also draw the unknown cells inside the grid's bounds as a translucent grey hull.
  bool show_unknown = false;
  /// Opacity of those hulls.
  double context_opacity = 0.08;
  /// Draw every face in one flat colour (`flat_color`) instead of by p (no scalar bar).
  bool flat = false;
  /// The flat colour.
  Rgb flat_color{0.72, 0.72, 0.72};
  /// Also build a coarser copy of the selected cells (coarsenGrid, cells 4x as large) that an
  /// interactive view shows while its camera moves (selectCoarseDetail in vtk/LevelOfDetail.h),
  /// when the full mesh has at least `lod_min_quads` quads. Still pictures always show the full
  /// detail; headless renders leave this off to skip the extra mesh.
  bool level_of_detail = false;
  /// Quads from which the coarse copy is built.
  std::size_t lod_min_quads = 150000;
};

/// Gradient arrows (analysis::sampleArrows) as glyphs: colour by magnitude, length from half of
/// max_length (magnitude 0) to max_length (the largest magnitude).
struct ArrowLayer {
  /// The samples; shared, never copied.
  std::shared_ptr<const ArrowSamples> arrows;
  /// Length of the longest arrow, metres; 0 = 1.5 x the spacing of the samples
  /// (ArrowSamples::spacing; without it the smallest distance between consecutive ones, 0.15 m
  /// for a single sample).
  double max_length = 0.0;
  /// Colour map over [0, largest magnitude].
  ColorMapName color_map = ColorMapName::Viridis;
};

/// Streamlines (analysis::traceStreamlines) as polylines of one colour.
struct StreamlineLayer {
  /// The lines; shared, never copied.
  std::shared_ptr<const std::vector<Streamline>> lines;
  /// Colour of the lines.
  Rgb color{0.85, 0.33, 0.10};
  /// Line width in pixels.
  double line_width = 2.0;
};

/// A path preview as a thick polyline with a start marker (green) and a goal marker (red).
struct PathLayer {
  /// The path; shared, never copied.
  std::shared_ptr<const PathPreview> path;
  /// Where the goal was (the path may not reach it).
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();
  /// Colour of the line.
  Rgb color{0.80, 0.10, 0.55};
  /// Line width in pixels.
  double line_width = 5.0;
  /// Radius of the markers, metres; 0 = 1.5 % of the scene's extent.
  double marker_radius = 0.0;
};

/// A slice (analysis::sliceGrid) as a textured quad placed on its plane.
struct SliceLayer {
  /// The image; shared, never copied.
  std::shared_ptr<const SliceImage> slice;
  /// Colour map over [0, 1].
  ColorMapName color_map = ColorMapName::Viridis;
  /// Unknown pixels transparent (true) or grey (false).
  bool unknown_transparent = true;
  /// The grey of unknown pixels when not transparent.
  Rgb unknown_color{0.80, 0.80, 0.80};
};

/// Parses a slice plane "X,Y,Z:NX,NY,NZ" (a point, metres, and a non-zero normal), the form of
/// `--slice` in `pvgrid render` and `pvgrid-workbench`; throws InvalidArgument.
SlicePlane parseSlicePlane(const std::string& text);

/// How an iso-surface is coloured.
enum class IsoColoring {
  Value,   ///< One colour: the colour map at the iso value (as the voxel view colours that p).
  Height,  ///< By z, with a scalar bar "height [m]".
};

/// The iso-probability surface p = iso_p of a dense volume.
struct IsoSurfaceLayer {
  /// The volume (unknown cells at the prior 0.5); shared, never copied.
  std::shared_ptr<const DenseVolume> volume;
  /// The iso value, 0 < iso_p < 1.
  double iso_p = 0.6;
  /// Colouring.
  IsoColoring coloring = IsoColoring::Value;
  /// Colour map.
  ColorMapName color_map = ColorMapName::Viridis;
};

}  // namespace pvgrid
