#include "MapLayerJob.h"

#include <QObject>
#include <QStringList>

#include <exception>

namespace pvgrid::widgets {

MapLayerResult computeMapLayers(const MapLayerJob& job) {
  MapLayerResult result;
  result.id = job.id;
  result.map = job.map;
  result.clip_z = job.clip_z;
  const MapLayerOptions& o = job.options;
  try {
    const AnalysisField field = job.field ? *job.field : analysisFieldOf(*job.map, job.clip_z);
    result.field = field;
    QStringList parts;
    GradientArrowLayerOptions arrow_options;
    arrow_options.stride = o.arrow_spacing_cells;
    arrow_options.min_magnitude_share = o.min_magnitude_share;
    result.arrows = gradientArrowLayer(*field.gradient, arrow_options);
    if (o.arrows) {
      parts << QObject::tr("%1 arrows, every %2 cells")
                   .arg(result.arrows->arrows->size())
                   .arg(result.arrows->arrows->stride);
    }
    if (o.streamlines) {
      const std::vector<Eigen::Vector3d> seeds =
          job.picked ? seedsAroundCell(*job.map, *job.picked)
                     : spreadSeeds(*result.arrows->arrows, static_cast<std::size_t>(o.max_seeds));
      StreamlineLayerOptions line_options;
      line_options.trace.max_length = o.streamline_length;
      result.streamlines = streamlineLayer(*field.gradient, seeds, line_options);
      parts << QObject::tr("%1 streamlines (%2)")
                   .arg(result.streamlines->lines->size())
                   .arg(job.picked ? QObject::tr("around the picked cell")
                                   : QObject::tr("from the arrows"));
    }
    if (o.path && job.start) {
      result.path = pathPreviewLayer(field, *job.start, job.goal);
      parts << QObject::tr("path %1 m: %2")
                   .arg(result.path->path->length, 0, 'f', 2)
                   .arg(QString::fromStdString(result.path->path->reason));
    } else if (o.path) {
      parts << QObject::tr("path: needs a stop (a map file alone has none)");
    }
    result.message = parts.join('\n');
  } catch (const std::exception& e) {
    result.message = QObject::tr("map layers: %1").arg(QString::fromUtf8(e.what()));
  }
  return result;
}

}  // namespace pvgrid::widgets
