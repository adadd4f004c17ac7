#include "pvgrid/widgets/PickedCell.h"

#include <QObject>
#include <QStringList>

namespace pvgrid::widgets {
namespace {

QString stopList(const CellHistory& history, bool hits) {
  QStringList stops;
  std::size_t beams = 0;
  for (const StopCellEvidence& e : history.stops) {
    if (hits ? e.hit : e.crossed) {
      stops << QString::number(e.stop);
      beams += hits ? e.hit_beams : e.crossing_beams;
    }
  }
  if (stops.isEmpty())
    return QObject::tr("none");
  return QObject::tr("%1 (%2 beams)").arg(stops.join(", ")).arg(beams);
}

QString vectorText(const Eigen::Vector3d& v) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(v.x(), 0, 'f', 3)
      .arg(v.y(), 0, 'f', 3)
      .arg(v.z(), 0, 'f', 3);
}

}  // namespace

PickedCell describeCell(const VoxelGrid& grid, const VoxelKey& key, int step) {
  PickedCell cell;
  cell.valid = true;
  cell.key = key;
  cell.center = grid.centerOf(key);
  cell.step = step;
  const CellView view = grid.cell(key);
  cell.observed = view.observed;
  cell.log_odds = view.log_odds;
  cell.probability = grid.probability(key);
  cell.state = grid.state(key);
  return cell;
}

QString cellStateName(CellState state) {
  switch (state) {
    case CellState::Occupied:
      return QObject::tr("occupied");
    case CellState::Free:
      return QObject::tr("free");
    case CellState::Unknown:
      break;
  }
  return QObject::tr("unknown");
}

QString hitStopList(const CellHistory& history) {
  return stopList(history, true);
}

QString crossingStopList(const CellHistory& history) {
  return stopList(history, false);
}

QString pickedCellText(const PickedCell& cell) {
  if (!cell.valid)
    return QObject::tr(
        "No cell picked: click a voxel in the map view (press and release "
        "without moving; a drag orbits the camera).");
  QStringList lines;
  lines << QObject::tr("cell (%1, %2, %3)").arg(cell.key.x).arg(cell.key.y).arg(cell.key.z);
  lines << QObject::tr("centre %1 m").arg(vectorText(cell.center));
  if (cell.surface_point)
    lines << QObject::tr("surface %1 m").arg(vectorText(*cell.surface_point));
  lines << QObject::tr("map after step %1").arg(cell.step);
  lines << QObject::tr("p = %1, L = %2")
               .arg(cell.probability, 0, 'f', 4)
               .arg(cell.log_odds, 0, 'f', 3);
  lines << QObject::tr("state: %1").arg(cellStateName(cell.state));
  if (cell.history) {
    lines << QObject::tr("hit by stops: %1").arg(hitStopList(*cell.history));
    lines << QObject::tr("crossed by stops: %1").arg(crossingStopList(*cell.history));
    if (cell.history->hitStops() == 0 && cell.history->crossingStops() == 0 &&
        cell.state != CellState::Unknown) {
      // Observed, though no beam ended in it or crossed it: relaxed integration spread the
      // hits of neighbouring cells into it (a Gaussian of the range and pose uncertainty).
      lines << QObject::tr(
          "(its p comes from hits in neighbouring cells, spread by relaxed "
          "integration)");
    }
  } else {
    lines << cell.history_note;
  }
  return lines.join('\n');
}

}  // namespace pvgrid::widgets
