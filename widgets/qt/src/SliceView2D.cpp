#include "pvgrid/widgets/SliceView2D.h"

#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <vector>

#include "pvgrid/scene/MapLayers.h"

namespace pvgrid::widgets {
namespace {

/// Margins around the image: tick labels left and below, the colour bar right.
constexpr double kLeft = 58.0;
constexpr double kTop = 10.0;
constexpr double kBottom = 36.0;

int toByte(double channel) {
  return static_cast<int>(std::lround(std::clamp(channel, 0.0, 1.0) * 255.0));
}

/// How an image axis is labelled: by the world coordinate it runs along when it is a world
/// axis (value = start + sign * t, t metres from the image's edge), else by the distance t.
struct AxisLabel {
  QString name = QStringLiteral("u");
  double start = 0.0;
  double sign = 1.0;
};

AxisLabel axisLabel(const Eigen::Vector3d& axis, const Eigen::Vector3d& corner,
                    const char* in_plane) {
  AxisLabel label;
  label.name = QString::fromLatin1(in_plane);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(axis[k]) > 1.0 - 1e-9) {
      label.name = QString(QChar("xyz"[k]));
      label.start = corner[k];
      label.sign = axis[k] > 0.0 ? 1.0 : -1.0;
    }
  }
  return label;
}

/// A round step (1, 2 or 5 times a power of ten) giving about `count` ticks over `extent`.
double tickStep(double extent, int count) {
  const double raw = std::max(extent, 1e-9) / std::max(count, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * decade >= raw)
      return m * decade;
  }
  return 10.0 * decade;
}

QString tickText(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return QString::number(std::abs(value) < 0.5 * step * 1e-6 ? 0.0 : value, 'f', decimals);
}

/// The next smaller round step: 5 -> 2 -> 1 -> 0.5 times the same power of ten.
double smallerTickStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double m = step / decade;
  return m > 3.0 ? 2.0 * decade : (m > 1.5 ? decade : 0.5 * decade);
}

/// Tick positions t (metres from the image's edge) and texts along an axis of `length`.
std::vector<std::pair<double, QString>> ticks(const AxisLabel& label, double length, int count) {
  const double a = label.start;
  const double b = label.start + label.sign * length;
  double step = 0.0;
  const std::vector<double> values = axisTickValues(std::min(a, b), std::max(a, b), count, &step);
  std::vector<std::pair<double, QString>> out;
  for (const double v : values)
    out.emplace_back((v - label.start) * label.sign, tickText(v, step));
  return out;
}

}  // namespace

std::vector<double> axisTickValues(double lo, double hi, int count, double* step_out) {
  double step = tickStep(hi - lo, count);
  std::vector<double> values;
  for (int tries = 0; tries < 8; ++tries) {
    values.clear();
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
      values.push_back(k * step);
    if (values.size() >= 2 || !(hi > lo))
      break;
    step = smallerTickStep(step);
  }
  if (step_out)
    *step_out = step;
  return values;
}

std::vector<double> colorBarTicks(double bar_height, double label_height) {
  // Labels at least a line and a bit apart: quarters, halves, or the two ends.
  const double gap = 1.15 * label_height;
  if (bar_height >= 4.0 * gap)
    return {0.0, 0.25, 0.5, 0.75, 1.0};
  if (bar_height >= 2.0 * gap)
    return {0.0, 0.5, 1.0};
  return {0.0, 1.0};
}

QRgb slicePixelColor(ColorMapName color_map, float probability, bool unknown) {
  const Rgb c = unknown ? SliceLayer{}.unknown_color : sampleColorMap(color_map, probability);
  return qRgb(toByte(c.r), toByte(c.g), toByte(c.b));
}

SliceView2D::SliceView2D(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(240, 180);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addStretch(1);
  readout_ = new QLabel(this);
  readout_->setObjectName("sliceReadout");
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_->setWordWrap(true);  // a narrow dock wraps the readout rather than cutting it
  layout->addWidget(readout_);
  setNote(tr("no slice: open a map"));
}

void SliceView2D::setSlice(std::shared_ptr<const SliceImage> slice, ColorMapName color_map) {
  slice_ = std::move(slice);
  color_map_ = color_map;
  image_ = QImage();
  if (slice_ && !slice_->isEmpty()) {
    const SliceImage& s = *slice_;
    image_ = QImage(s.width, s.height, QImage::Format_RGB32);
    for (int j = 0; j < s.height; ++j) {
      auto* row = reinterpret_cast<QRgb*>(image_.scanLine(s.height - 1 - j));
      for (int i = 0; i < s.width; ++i) {
        const std::size_t n = static_cast<std::size_t>(i) + static_cast<std::size_t>(s.width) * j;
        row[i] = slicePixelColor(color_map, s.probability[n], s.unknown[n] != 0);
      }
    }
  }
  readout_->setText(hint());
  update();
}

void SliceView2D::setNote(const QString& note) {
  note_ = note;
  readout_->setText(hint());
  update();
}

QString SliceView2D::hint() const {
  if (image_.isNull())
    return note_;
  return tr("%1 x %2 pixels of %3 m; grey: unknown. Point at the slice to read p.")
      .arg(slice_->width)
      .arg(slice_->height)
      .arg(slice_->pixel_size, 0, 'g', 3);
}

double SliceView2D::rightMargin() const {
  // The colour bar's column: a gap, the bar, its tick, and the widest label ("unknown").
  const QFontMetricsF metrics(font());
  return 12.0 + 14.0 + 5.0 + metrics.horizontalAdvance(tr("unknown")) + 6.0;
}

QRectF SliceView2D::plotRect() const {
  const double bottom = readout_->geometry().top() - 2.0;
  return QRectF(QPointF(kLeft, kTop), QPointF(width() - rightMargin(), bottom - kBottom));
}

QRectF SliceView2D::imageRect() const {
  if (image_.isNull())
    return {};
  const QRectF plot = plotRect();
  if (plot.width() <= 0.0 || plot.height() <= 0.0)
    return {};
  const double scale = std::min(plot.width() / slice_->width, plot.height() / slice_->height);
  const QSizeF size(scale * slice_->width, scale * slice_->height);
  return QRectF(plot.center() - QPointF(0.5 * size.width(), 0.5 * size.height()), size);
}

SlicePixel SliceView2D::pixelAt(const QPointF& widget_pos) const {
  const QRectF image = imageRect();
  if (image.isEmpty())
    return {};
  const double fi = (widget_pos.x() - image.left()) / image.width() * slice_->width;
  const double fj = (image.bottom() - widget_pos.y()) / image.height() * slice_->height;
  return slice_->pixel(static_cast<int>(std::floor(fi)), static_cast<int>(std::floor(fj)));
}

QPointF SliceView2D::widgetPosOf(int i, int j) const {
  const QRectF image = imageRect();
  if (image.isEmpty())
    return {};
  const double scale = image.width() / slice_->width;
  return {image.left() + (i + 0.5) * scale, image.bottom() - (j + 0.5) * scale};
}

std::optional<Eigen::Vector3d> SliceView2D::worldAt(const QPointF& widget_pos) const {
  if (!pixelAt(widget_pos).inside)
    return std::nullopt;
  const QRectF image = imageRect();
  const double metres = slice_->pixel_size * slice_->width / image.width();
  const double tu = (widget_pos.x() - image.left()) * metres;
  const double tv = (image.bottom() - widget_pos.y()) * metres;
  const PlaneBasis& b = slice_->basis;
  const Eigen::Vector3d corner = slice_->origin - 0.5 * slice_->pixel_size * (b.u + b.v);
  return Eigen::Vector3d(corner + tu * b.u + tv * b.v);
}

std::optional<double> SliceView2D::valueAt(const QPointF& widget_pos) const {
  const SlicePixel pixel = pixelAt(widget_pos);
  if (!pixel.inside || pixel.unknown)
    return std::nullopt;
  return pixel.probability;
}

QString SliceView2D::readoutAt(const QPointF& widget_pos) const {
  const SlicePixel pixel = pixelAt(widget_pos);
  if (!pixel.inside)
    return {};
  const Eigen::Vector3d w = *worldAt(widget_pos);
  const QString where = QStringLiteral("x %1  y %2  z %3 m")
                            .arg(w.x(), 0, 'f', 3)
                            .arg(w.y(), 0, 'f', 3)
                            .arg(w.z(), 0, 'f', 3);
  if (pixel.unknown)
    return where + tr(": unknown");
  return where + QStringLiteral(": p %1").arg(static_cast<double>(pixel.probability), 0, 'f', 3);
}

QString SliceView2D::readout() const {
  return readout_->text();
}

void SliceView2D::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const QRectF image = imageRect();
  if (image.isEmpty()) {
    painter.setPen(palette().color(QPalette::PlaceholderText));
    painter.drawText(plotRect(), Qt::AlignCenter | Qt::TextWordWrap, note_);
    return;
  }
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(image, image_);
  painter.setPen(palette().color(QPalette::Text));
  painter.drawRect(image);
  paintAxes(painter, image);
  paintColorBar(painter, image);
}

void SliceView2D::paintAxes(QPainter& painter, const QRectF& image) const {
  const SliceImage& s = *slice_;
  const Eigen::Vector3d corner = s.origin - 0.5 * s.pixel_size * (s.basis.u + s.basis.v);
  const double per_metre = image.width() / (s.pixel_size * s.width);
  const QFontMetricsF metrics(painter.font());
  const AxisLabel u = axisLabel(s.basis.u, corner, "u");
  const AxisLabel v = axisLabel(s.basis.v, corner, "v");
  const double u_length = s.pixel_size * s.width;
  const double v_length = s.pixel_size * s.height;
  for (const auto& [t, text] : ticks(u, u_length, std::max(2, int(image.width() / 70)))) {
    const double x = image.left() + t * per_metre;
    painter.drawLine(QPointF(x, image.bottom()), QPointF(x, image.bottom() + 4));
    const double w = metrics.horizontalAdvance(text);
    painter.drawText(QPointF(x - 0.5 * w, image.bottom() + 4 + metrics.ascent()), text);
  }
  for (const auto& [t, text] : ticks(v, v_length, std::max(2, int(image.height() / 40)))) {
    const double y = image.bottom() - t * per_metre;
    painter.drawLine(QPointF(image.left() - 4, y), QPointF(image.left(), y));
    const double w = metrics.horizontalAdvance(text);
    painter.drawText(QPointF(image.left() - 6 - w, y + 0.35 * metrics.ascent()), text);
  }
  const QString u_name = u.name + QStringLiteral(" [m]");
  painter.drawText(QPointF(image.center().x() - 0.5 * metrics.horizontalAdvance(u_name),
                           image.bottom() + 6 + metrics.ascent() + metrics.height()),
                   u_name);
  painter.save();
  painter.translate(image.left() - kLeft + 4 + metrics.ascent(), image.center().y());
  painter.rotate(-90.0);
  const QString v_name = v.name + QStringLiteral(" [m]");
  painter.drawText(QPointF(-0.5 * metrics.horizontalAdvance(v_name), 0.0), v_name);
  painter.restore();
}

void SliceView2D::paintColorBar(QPainter& painter, const QRectF& image) const {
  const QFontMetricsF metrics(painter.font());
  const double x = width() - rightMargin() + 12.0;
  // As tall as the image, but never so short that the five labels overlap (a flat slice).
  const QRectF plot = plotRect();
  const double height = std::max(image.height(), std::min(plot.height(), 6.0 * metrics.height()));
  const double top = std::max(plot.top(), image.center().y() - 0.5 * height);
  const QRectF bar(x, top + metrics.height(), 14.0,
                   std::max(20.0, height - 2.5 * metrics.height()));
  const int bands = std::max(2, static_cast<int>(bar.height()));
  for (int k = 0; k < bands; ++k) {
    const double p = (k + 0.5) / bands;
    const double y = bar.bottom() - (k + 1) * bar.height() / bands;
    painter.fillRect(QRectF(bar.left(), y, bar.width(), bar.height() / bands + 0.5),
                     QColor(slicePixelColor(color_map_, static_cast<float>(p), false)));
  }
  painter.drawRect(bar);
  painter.drawText(QPointF(bar.left(), bar.top() - metrics.descent() - 2), QStringLiteral("p"));
  for (const double p : colorBarTicks(bar.height(), metrics.height())) {
    const double y = bar.bottom() - p * bar.height();
    painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 3, y));
    painter.drawText(QPointF(bar.right() + 5, y + 0.35 * metrics.ascent()),
                     QString::number(p, 'f', 2));
  }
  const QRectF unknown(bar.left(), bar.bottom() + 6, bar.width(), metrics.height() * 0.8);
  painter.fillRect(unknown, QColor(slicePixelColor(color_map_, 0.5f, true)));
  painter.drawRect(unknown);
  painter.drawText(QPointF(unknown.right() + 5, unknown.bottom() - 1), tr("unknown"));
}

void SliceView2D::mouseMoveEvent(QMouseEvent* event) {
  const QString text = readoutAt(event->localPos());
  readout_->setText(text.isEmpty() ? hint() : text);
  QWidget::mouseMoveEvent(event);
}

void SliceView2D::leaveEvent(QEvent* event) {
  readout_->setText(hint());
  QWidget::leaveEvent(event);
}

}  // namespace pvgrid::widgets
