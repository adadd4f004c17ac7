#include "pvgrid/widgets/PlotsPanel.h"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QStackedBarSeries>
#include <QtCharts/QValueAxis>

#include <QPen>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

#include "pvgrid/registration/StepRecord.h"
#include "pvgrid/widgets/WorkbenchSession.h"

using namespace QtCharts;

namespace pvgrid::widgets {
namespace {

const char* const kMarkerName = "current step";
const char* const kCompressionName = "log10(points / cell)";

/// Top of a value axis showing values up to `max`: a little head room, 1 when empty.
double axisTop(double max) {
  return max > 0.0 && std::isfinite(max) ? 1.1 * max : 1.0;
}

/// Smallest and largest y of `series` together with 0 (both 0 when empty).
std::pair<double, double> yExtent(const QXYSeries* series) {
  std::pair<double, double> extent{0.0, 0.0};
  for (const QPointF& p : series->pointsVector()) {
    extent.first = std::min(extent.first, p.y());
    extent.second = std::max(extent.second, p.y());
  }
  return extent;
}

/// Colours of the filters' pose-error series, in order of appearance.
QColor filterColor(std::size_t i) {
  static const QColor kColors[] = {QColor(31, 119, 180), QColor(214, 39, 40),
                                   QColor(44, 160, 44),  QColor(148, 103, 189),
                                   QColor(255, 127, 14), QColor(140, 86, 75)};
  return kColors[i % (sizeof(kColors) / sizeof(kColors[0]))];
}

}  // namespace

PlotsPanel::PlotsPanel(WorkbenchSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
  tabs_ = new QTabWidget(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tabs_);

  // The value axes' titles are units only (the legend names the series): the plots are often a
  // hundred pixels tall in their dock, where a longer vertical title is cut to "translati...".
  Plot& runtime = makePlot(Chart::Runtime, tr("Runtime"), tr("Runtime per step"), tr("ms"));
  bars_ = new QStackedBarSeries(runtime.chart);
  for (const QString& part : {tr("conversion"), tr("matching"), tr("fusion"), tr("integration"),
                              tr("gradient"), tr("target")}) {
    auto* set = new QBarSet(part, bars_);
    bars_->append(set);
    parts_.push_back(set);
  }
  runtime.chart->addSeries(bars_);
  // Six parts: a column of names beside the bars stays readable where a row would be cut.
  runtime.chart->legend()->setAlignment(Qt::AlignRight);
  // The bars sit on category positions 0..n-1; the (hidden) value axis spans the same
  // -0.5..n-0.5 so the current-step line meets its bar.
  categories_ = new QBarCategoryAxis(runtime.chart);
  categories_->setTitleText(tr("step"));
  runtime.chart->addAxis(categories_, Qt::AlignBottom);
  bars_->attachAxis(categories_);
  bars_->attachAxis(runtime.y);
  runtime.x->setVisible(false);
  // Series are drawn in the order they were added: the current-step line goes over the bars.
  runtime.chart->removeSeries(runtime.marker);
  runtime.chart->addSeries(runtime.marker);
  runtime.marker->attachAxis(runtime.x);
  runtime.marker->attachAxis(runtime.y);

  Plot& pose =
      makePlot(Chart::PoseError, tr("Pose error"), tr("Pose error against ground truth"), tr("mm"));
  rotation_axis_ = new QValueAxis(pose.chart);
  rotation_axis_->setTitleText(tr("deg (- -)"));
  pose.chart->addAxis(rotation_axis_, Qt::AlignRight);

  Plot& accuracy = makePlot(Chart::Accuracy, tr("Accuracy"),
                            tr("Accuracy of the map after each step"), tr("score"));
  f1_ = addLine(accuracy, tr("F1"), accuracy.y);
  precision_ = addLine(accuracy, tr("precision"), accuracy.y);
  recall_ = addLine(accuracy, tr("recall"), accuracy.y);

  Plot& compression =
      makePlot(Chart::Compression, tr("Compression"), tr("Compression of the map"), tr("log10"));
  compression_ = addLine(compression, kCompressionName, compression.y);

  connect(&session_, &WorkbenchSession::datasetChanged, this, &PlotsPanel::clear);
  connect(&session_, &WorkbenchSession::stepCompleted, this, [this](int step) {
    addPoseError(step);
    rebuild();
  });
  connect(&session_, &WorkbenchSession::stepChanged, this, [this] {
    if (plotted_steps_ != session_.completedSteps())
      rebuild();  // a re-run dropped the later steps
    moveMarkers();
  });
  clear();
}

PlotsPanel::~PlotsPanel() = default;

PlotsPanel::Plot& PlotsPanel::makePlot(Chart which, const QString& tab, const QString& title,
                                       const QString& y_title) {
  Plot& plot = plots_[static_cast<int>(which)];
  plot.chart = new QChart;
  plot.chart->setTitle(title);
  plot.chart->legend()->setAlignment(Qt::AlignBottom);
  plot.chart->setMargins(QMargins(4, 4, 4, 4));
  plot.x = new QValueAxis(plot.chart);
  plot.x->setTitleText(tr("step"));
  plot.x->setLabelFormat("%.0f");
  plot.x->setTickType(QValueAxis::TicksDynamic);
  plot.x->setTickAnchor(0.0);
  plot.y = new QValueAxis(plot.chart);
  plot.y->setTitleText(y_title);
  plot.chart->addAxis(plot.x, Qt::AlignBottom);
  plot.chart->addAxis(plot.y, Qt::AlignLeft);
  plot.marker = new QLineSeries(plot.chart);
  plot.marker->setName(kMarkerName);
  plot.marker->setPen(QPen(QColor(120, 120, 120), 1.5, Qt::DashLine));
  plot.chart->addSeries(plot.marker);
  plot.marker->attachAxis(plot.x);
  plot.marker->attachAxis(plot.y);
  for (QLegendMarker* m : plot.chart->legend()->markers(plot.marker))
    m->setVisible(false);
  auto* view = new QChartView(plot.chart, tabs_);
  view->setRenderHint(QPainter::Antialiasing);
  tabs_->addTab(view, tab);
  return plot;
}

QLineSeries* PlotsPanel::addLine(Plot& plot, const QString& name, QValueAxis* y) {
  auto* series = new QLineSeries(plot.chart);
  series->setName(name);
  series->setPointsVisible(true);
  plot.chart->addSeries(series);
  series->attachAxis(plot.x);
  series->attachAxis(y);
  return series;
}

QChart& PlotsPanel::chart(Chart which) const {
  return *plots_[static_cast<int>(which)].chart;
}

void PlotsPanel::showChart(Chart which) {
  tabs_->setCurrentIndex(static_cast<int>(which));
}

QStringList PlotsPanel::seriesNames(Chart which) const {
  QStringList names;
  if (which == Chart::Runtime) {
    for (const QBarSet* set : parts_)
      names << set->label();
    return names;
  }
  for (const QAbstractSeries* series : chart(which).series()) {
    if (series->name() != kMarkerName)
      names << series->name();
  }
  return names;
}

QVector<QPointF> PlotsPanel::seriesPoints(Chart which, const QString& name) const {
  QVector<QPointF> points;
  if (which == Chart::Runtime) {
    for (const QBarSet* set : parts_) {
      if (set->label() != name)
        continue;
      for (int i = 0; i < set->count(); ++i)
        points.push_back(QPointF(i, set->at(i)));
    }
    return points;
  }
  for (QAbstractSeries* series : chart(which).series()) {
    if (series->name() == name && series->name() != kMarkerName)
      return static_cast<QXYSeries*>(series)->pointsVector();
  }
  return points;
}

double PlotsPanel::markerStep(Chart which) const {
  const QLineSeries* marker = plots_[static_cast<int>(which)].marker;
  return marker->isVisible() && marker->count() > 0 ? marker->at(0).x() : -1.0;
}

QPointF PlotsPanel::axisRange(Chart which, Qt::Orientation orientation) const {
  const Plot& plot = plots_[static_cast<int>(which)];
  const QValueAxis* axis = orientation == Qt::Vertical ? plot.y : plot.x;
  return QPointF(axis->min(), axis->max());
}

PlotsPanel::FilterSeries& PlotsPanel::filterSeries(const QString& filter) {
  auto it = filters_.find(filter);
  if (it != filters_.end())
    return it->second;
  Plot& plot = plots_[static_cast<int>(Chart::PoseError)];
  const QColor color = filterColor(filters_.size());
  FilterSeries series;
  series.translation = addLine(plot, filter + " [mm]", plot.y);
  series.translation->setPen(QPen(color, 2.0));
  series.rotation = addLine(plot, filter + " [deg]", rotation_axis_);
  // Lighter as well as dashed: the legend shows colours, not line styles.
  series.rotation->setPen(QPen(color.lighter(160), 1.5, Qt::DashLine));
  return filters_.emplace(filter, series).first->second;
}

void PlotsPanel::clear() {
  Plot& pose = plots_[static_cast<int>(Chart::PoseError)];
  for (auto& [filter, series] : filters_) {
    for (QLineSeries* s : {series.translation, series.rotation}) {
      pose.chart->removeSeries(s);
      delete s;
    }
  }
  filters_.clear();
  rebuild();
}

void PlotsPanel::addPoseError(int step) {
  const StepResult* result = session_.result(step);
  if (!result)
    return;
  const StepRecord& r = result->record;
  // Against the ground truth when known, else against the reference poses (3DTK .frames).
  const std::optional<PoseError>& error = r.pose_error ? r.pose_error : r.reference_error;
  if (!error)
    return;
  reference_only_ = !r.pose_error;
  FilterSeries& series = filterSeries(QString::fromStdString(r.filter));
  // A run of this filter from `step` replaces its points from there on.
  for (QLineSeries* s : {series.translation, series.rotation}) {
    QVector<QPointF> points = s->pointsVector();
    points.erase(std::remove_if(points.begin(), points.end(),
                                [step](const QPointF& p) { return p.x() >= step; }),
                 points.end());
    s->replace(points);
  }
  series.translation->append(step, 1000.0 * error->translation_m);
  series.rotation->append(step, error->rotation_deg);
}

void PlotsPanel::rebuild() {
  const int n = session_.hasSweeps() ? session_.completedSteps() : 0;
  QVector<QList<qreal>> parts(parts_.size());
  QVector<QPointF> f1, precision, recall, compression;
  QStringList steps;
  for (int k = 0; k < n; ++k) {
    const StepRecord& r = session_.result(k)->record;
    const StepTimings& t = r.timings;
    const double values[] = {t.conversion_ms,  t.matching_ms, t.fusion_ms,
                             t.integration_ms, t.gradient_ms, t.target_ms};
    for (int i = 0; i < parts_.size(); ++i)
      parts[i] << values[i];
    steps << QString::number(k);
    if (r.accuracy) {
      f1 << QPointF(k, r.accuracy->f1);
      precision << QPointF(k, r.accuracy->precision);
      recall << QPointF(k, r.accuracy->recall);
    }
    if (r.compression.occupied_cells > 0)
      compression << QPointF(k, r.compression.log10_ratio);
  }
  for (int i = 0; i < parts_.size(); ++i) {
    parts_[i]->remove(0, parts_[i]->count());
    parts_[i]->append(parts[i]);
  }
  categories_->setCategories(steps);
  f1_->replace(f1);
  precision_->replace(precision);
  recall_->replace(recall);
  compression_->replace(compression);
  plotted_steps_ = n;
  rescale();
  moveMarkers();
}

void PlotsPanel::rescale() {
  const int n = std::max(1, plotted_steps_);
  const double tick = std::max(1.0, std::ceil(n / 10.0));
  for (Plot& plot : plots_) {
    plot.x->setRange(-0.5, n - 0.5);
    plot.x->setTickInterval(tick);
  }
  double runtime = 0.0;
  for (int k = 0; k < plotted_steps_; ++k) {
    double sum = 0.0;
    for (const QBarSet* set : parts_)
      sum += set->at(k);
    runtime = std::max(runtime, sum);
  }
  plots_[static_cast<int>(Chart::Runtime)].y->setRange(0.0, axisTop(runtime));
  double mm = 0.0, deg = 0.0;
  for (const auto& [filter, series] : filters_) {
    mm = std::max(mm, yExtent(series.translation).second);
    deg = std::max(deg, yExtent(series.rotation).second);
  }
  plots_[static_cast<int>(Chart::PoseError)].y->setRange(0.0, axisTop(mm));
  rotation_axis_->setRange(0.0, axisTop(deg));
  plots_[static_cast<int>(Chart::PoseError)].chart->setTitle(
      filters_.empty()  ? tr("Pose error (no ground truth)")
      : reference_only_ ? tr("Pose difference from the reference poses")
                        : tr("Pose error against ground truth"));
  // 0 to 1 in fifths (ticks at 0.2, 0.4, ...: the values' own range, nothing above 1).
  QValueAxis* f1_axis = plots_[static_cast<int>(Chart::Accuracy)].y;
  f1_axis->setRange(0.0, 1.0);
  f1_axis->setTickCount(6);
  f1_axis->setLabelFormat("%.1f");
  plots_[static_cast<int>(Chart::Accuracy)].chart->setTitle(
      f1_->count() == 0 ? tr("Accuracy (no ground truth)")
                        : tr("Accuracy of the map after each step"));
  // Below zero when a map has more occupied cells than raw points (sparse scans at a fine
  // resolution, e.g. 3DTK scans at 5 cm: 0.6 points per cell, log10 -0.2).
  const auto [lowest, highest] = yExtent(compression_);
  plots_[static_cast<int>(Chart::Compression)].y->setRange(lowest < 0.0 ? 1.1 * lowest : 0.0,
                                                           axisTop(highest));
  for (Plot& plot : plots_) {
    if (&plot != &plots_[static_cast<int>(Chart::Accuracy)])
      plot.y->applyNiceNumbers();
    plot.marker_top = plot.y->max();
  }
  rotation_axis_->applyNiceNumbers();
}

void PlotsPanel::moveMarkers() {
  const int k = session_.currentStep();
  const bool shown = session_.hasSweeps() && k >= 0;
  for (Plot& plot : plots_) {
    plot.marker->setVisible(shown);
    if (shown)
      plot.marker->replace(QVector<QPointF>{QPointF(k, 0.0), QPointF(k, plot.marker_top)});
    for (QLegendMarker* m : plot.chart->legend()->markers(plot.marker))
      m->setVisible(false);
  }
}

}  // namespace pvgrid::widgets
