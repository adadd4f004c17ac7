#pragma once
/// \file HistogramRangeWidget.h
/// A histogram of p over [0, 1] with a two-handle range on top of it: drag either handle (or
/// click near one) to move it; the selected range is shaded.

#include <QWidget>

#include <cstddef>
#include <vector>

namespace pvgrid::widgets {

/// Histogram bars plus a [low, high] selection in [0, 1].
class HistogramRangeWidget : public QWidget {
  Q_OBJECT
 public:
  explicit HistogramRangeWidget(QWidget* parent = nullptr);

  /// Bin counts over [0, 1] in equal bins (drawn on a logarithmic count scale).
  void setCounts(std::vector<std::size_t> counts);
  /// Sets the range (clamped to [0, 1], low <= high) without emitting rangeChanged.
  void setRange(double low, double high);
  /// Lower end.
  double low() const { return low_; }
  /// Upper end.
  double high() const { return high_; }
  QSize sizeHint() const override { return {260, 90}; }

 signals:
  /// The user moved a handle.
  void rangeChanged(double low, double high);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;

 private:
  double valueAt(int x) const;
  int xOf(double value) const;
  void dragTo(int x);

  std::vector<std::size_t> counts_;
  double low_ = 0.5;
  double high_ = 1.0;
  int dragging_ = -1;  // 0 = low handle, 1 = high handle
};

}  // namespace pvgrid::widgets
