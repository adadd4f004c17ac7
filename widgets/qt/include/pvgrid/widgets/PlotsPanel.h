#pragma once
/// \file PlotsPanel.h
/// Charts of the session's steps (Qt Charts), one tab each: the runtime of each step stacked by
/// its parts, the pose error of each stop per filter run (earlier filters stay for comparison
/// until another dataset is opened), the accuracy (F1, precision, recall) and the compression of
/// the map after each step. They update as steps complete and mark the current step.

#include <QPointF>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>

#include <map>

class QTabWidget;

namespace QtCharts {
class QBarCategoryAxis;
class QBarSet;
class QChart;
class QLineSeries;
class QStackedBarSeries;
class QValueAxis;
}  // namespace QtCharts

namespace pvgrid::widgets {

class WorkbenchSession;

/// The four charts of the session.
class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  /// The charts, in tab order.
  enum class Chart { Runtime, PoseError, Accuracy, Compression };

  explicit PlotsPanel(WorkbenchSession& session, QWidget* parent = nullptr);
  ~PlotsPanel() override;

  /// The chart (its axes and series).
  QtCharts::QChart& chart(Chart which) const;
  /// Shows the chart's tab.
  void showChart(Chart which);
  /// Names of the chart's data series in order (not the current-step marker). Runtime: the parts
  /// ("conversion", "matching", "fusion", "integration", "gradient", "target"); pose error:
  /// "<filter> [mm]" and "<filter> [deg]" per filter run; accuracy: "F1", "precision", "recall";
  /// compression: "log10(points / cell)".
  QStringList seriesNames(Chart which) const;
  /// The points (step, value) of the named series; empty when there is no such series.
  QVector<QPointF> seriesPoints(Chart which, const QString& name) const;
  /// The step the chart's current-step line is drawn at, -1 when it is hidden.
  double markerStep(Chart which) const;
  /// The range of the chart's first value axis (Qt::Vertical) or of its step axis.
  QPointF axisRange(Chart which, Qt::Orientation orientation) const;

 private:
  struct Plot {
    QtCharts::QChart* chart = nullptr;
    QtCharts::QValueAxis* x = nullptr;
    QtCharts::QValueAxis* y = nullptr;
    QtCharts::QLineSeries* marker = nullptr;
    double marker_top = 1.0;
  };
  /// The pose-error series of one filter.
  struct FilterSeries {
    QtCharts::QLineSeries* translation = nullptr;
    QtCharts::QLineSeries* rotation = nullptr;
  };

  Plot& makePlot(Chart which, const QString& tab, const QString& title, const QString& y_title);
  QtCharts::QLineSeries* addLine(Plot& plot, const QString& name, QtCharts::QValueAxis* y);
  FilterSeries& filterSeries(const QString& filter);
  void clear();
  void rebuild();
  void addPoseError(int step);
  void rescale();
  void moveMarkers();

  WorkbenchSession& session_;
  QTabWidget* tabs_ = nullptr;
  Plot plots_[4];
  int plotted_steps_ = 0;
  QtCharts::QStackedBarSeries* bars_ = nullptr;
  QtCharts::QBarCategoryAxis* categories_ = nullptr;
  QVector<QtCharts::QBarSet*> parts_;
  QtCharts::QValueAxis* rotation_axis_ = nullptr;
  std::map<QString, FilterSeries> filters_;
  /// True when the pose-error series are against reference poses (no ground truth).
  bool reference_only_ = false;
  QtCharts::QLineSeries* f1_ = nullptr;
  QtCharts::QLineSeries* precision_ = nullptr;
  QtCharts::QLineSeries* recall_ = nullptr;
  QtCharts::QLineSeries* compression_ = nullptr;
};

}  // namespace pvgrid::widgets
