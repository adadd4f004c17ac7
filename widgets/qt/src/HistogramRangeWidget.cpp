#include "pvgrid/widgets/HistogramRangeWidget.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace pvgrid::widgets {
namespace {
constexpr int kMargin = 6;
}

HistogramRangeWidget::HistogramRangeWidget(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(70);
  setMouseTracking(false);
  setToolTip(
      tr("Histogram of p over the observed cells (log scale); drag the handles to "
         "choose the cells shown"));
}

void HistogramRangeWidget::setCounts(std::vector<std::size_t> counts) {
  counts_ = std::move(counts);
  update();
}

void HistogramRangeWidget::setRange(double low, double high) {
  low_ = std::clamp(low, 0.0, 1.0);
  high_ = std::clamp(high, low_, 1.0);
  update();
}

double HistogramRangeWidget::valueAt(int x) const {
  const int w = std::max(1, width() - 2 * kMargin);
  return std::clamp(static_cast<double>(x - kMargin) / w, 0.0, 1.0);
}

int HistogramRangeWidget::xOf(double value) const {
  return kMargin + static_cast<int>(std::lround(value * (width() - 2 * kMargin)));
}

void HistogramRangeWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QRect area = rect().adjusted(kMargin, kMargin, -kMargin, -kMargin);
  painter.fillRect(area, palette().base());
  painter.fillRect(QRect(QPoint(xOf(low_), area.top()), QPoint(xOf(high_), area.bottom())),
                   QColor(66, 135, 245, 60));
  if (!counts_.empty()) {
    const double top = std::log10(1.0 + *std::max_element(counts_.begin(), counts_.end()));
    const double bin = static_cast<double>(area.width()) / counts_.size();
    for (std::size_t b = 0; b < counts_.size(); ++b) {
      if (!counts_[b] || top <= 0.0)
        continue;
      const int h = static_cast<int>(area.height() * std::log10(1.0 + counts_[b]) / top);
      const double centre = (b + 0.5) / counts_.size();
      const bool in = centre >= low_ && centre <= high_;
      painter.fillRect(QRectF(area.left() + b * bin, area.bottom() - h, std::max(1.0, bin - 1), h),
                       in ? QColor(40, 90, 200) : QColor(160, 160, 160));
    }
  }
  painter.setPen(QPen(palette().text().color(), 2));
  for (double v : {low_, high_})
    painter.drawLine(xOf(v), area.top(), xOf(v), area.bottom());
  painter.setPen(palette().text().color());
  painter.drawRect(area);
}

void HistogramRangeWidget::mousePressEvent(QMouseEvent* event) {
  const int x = event->pos().x();
  dragging_ = std::abs(x - xOf(low_)) <= std::abs(x - xOf(high_)) ? 0 : 1;
  if (low_ == high_)
    dragging_ = valueAt(x) < low_ ? 0 : 1;
  dragTo(x);
}

void HistogramRangeWidget::mouseMoveEvent(QMouseEvent* event) {
  if (dragging_ >= 0)
    dragTo(event->pos().x());
}

void HistogramRangeWidget::mouseReleaseEvent(QMouseEvent*) {
  dragging_ = -1;
}

void HistogramRangeWidget::dragTo(int x) {
  const double v = valueAt(x);
  if (dragging_ == 0) {
    low_ = std::min(v, high_);
  } else {
    high_ = std::max(v, low_);
  }
  update();
  emit rangeChanged(low_, high_);
}

}  // namespace pvgrid::widgets
