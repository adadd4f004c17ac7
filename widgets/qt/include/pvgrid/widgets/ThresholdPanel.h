#pragma once
/// \file ThresholdPanel.h
/// The threshold panel: [p_min, p_max] as a two-handle range over a live histogram of p,
/// exact values in spin boxes, free/unknown context toggles, and the counts shown.

#include <QWidget>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace pvgrid::widgets {

class HistogramRangeWidget;
class SideBySideView;
class WorkbenchSession;

/// Controls which cells the map view draws.
class ThresholdPanel : public QWidget {
  Q_OBJECT
 public:
  ThresholdPanel(WorkbenchSession& session, SideBySideView& views, QWidget* parent = nullptr);

  /// Entry point: shows cells with p in (p_min, p_max] (p_min = 0.5 keeps "occupied" exact).
  void setRange(double p_min, double p_max);
  /// Shows free / unknown space as translucent hulls.
  void setContextVisible(bool free, bool unknown);

 private:
  void refreshHistogram();
  void refreshCounts();

  WorkbenchSession& session_;
  SideBySideView& views_;
  HistogramRangeWidget* histogram_ = nullptr;
  QDoubleSpinBox* min_ = nullptr;
  QDoubleSpinBox* max_ = nullptr;
  QCheckBox* free_ = nullptr;
  QCheckBox* unknown_ = nullptr;
  QLabel* counts_ = nullptr;
};

}  // namespace pvgrid::widgets
