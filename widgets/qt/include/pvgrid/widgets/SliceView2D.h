#pragma once
/// \file SliceView2D.h
/// A 2D view of a slice image: p coloured by the 3D view's colour map, unknown pixels grey, a
/// colour bar, the slice's extent in metres on its axes (u to the right, v up, as `pvgrid render
/// --view slice` looks at it), and a readout of the position and p under the mouse.

#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <memory>
#include <optional>
#include <vector>

#include "pvgrid/analysis/Slice.h"
#include "pvgrid/scene/ColorMap.h"

class QLabel;
class QPainter;

namespace pvgrid::widgets {

/// The p values labelled on a colour bar `bar_height` pixels tall with labels `label_height`
/// pixels high: 0, 0.25, ..., 1 when they fit without overlapping, else 0, 0.5, 1, else 0 and 1.
std::vector<double> colorBarTicks(double bar_height, double label_height);

/// The values labelled along an axis from `lo` to `hi` (metres): multiples of a round step (1, 2
/// or 5 times a power of ten) giving about `count` ticks, and at least two ticks (a smaller step
/// when the round one leaves one or none in the range, as on a small slice image), together with
/// that step.
std::vector<double> axisTickValues(double lo, double hi, int count, double* step = nullptr);

/// Draws one SliceImage, aspect ratio kept (square pixels).
class SliceView2D : public QWidget {
  Q_OBJECT
 public:
  explicit SliceView2D(QWidget* parent = nullptr);

  /// Shows `slice` (nullptr or empty: a note instead) coloured by `color_map` over p in [0, 1].
  void setSlice(std::shared_ptr<const SliceImage> slice,
                ColorMapName color_map = ColorMapName::Viridis);
  /// The slice shown (may be nullptr).
  std::shared_ptr<const SliceImage> slice() const { return slice_; }
  /// Its colour map.
  ColorMapName colorMap() const { return color_map_; }
  /// What is drawn instead of an empty slice ("no map", "the plane misses the map").
  void setNote(const QString& note);

  /// The slice pixel under a position in this widget (inside false off the image).
  SlicePixel pixelAt(const QPointF& widget_pos) const;
  /// The position in this widget of the centre of pixel (i, j).
  QPointF widgetPosOf(int i, int j) const;
  /// The point of the plane under a widget position, metres (nullopt off the image).
  std::optional<Eigen::Vector3d> worldAt(const QPointF& widget_pos) const;
  /// p of the pixel under a widget position; nullopt when it is unknown or off the image.
  std::optional<double> valueAt(const QPointF& widget_pos) const;
  /// The readout for a widget position: "x 1.250  y 0.400  z 0.300 m: p 0.734", or "...:
  /// unknown"; empty off the image.
  QString readoutAt(const QPointF& widget_pos) const;
  /// The readout label's text now (the readout under the mouse, or a hint).
  QString readout() const;
  /// Where the image is drawn in this widget.
  QRectF imageRect() const;
  /// The slice's pixels as colours, one per pixel, row 0 at the top (j = height - 1).
  const QImage& colouredImage() const { return image_; }

  /// Size hint for a dock.
  QSize sizeHint() const override { return {420, 320}; }

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  QRectF plotRect() const;
  /// Width kept free right of the image for the colour bar and its labels.
  double rightMargin() const;
  void paintAxes(QPainter& painter, const QRectF& image) const;
  void paintColorBar(QPainter& painter, const QRectF& image) const;
  QString hint() const;

  std::shared_ptr<const SliceImage> slice_;
  ColorMapName color_map_ = ColorMapName::Viridis;
  QImage image_;
  QString note_;
  QLabel* readout_ = nullptr;
};

/// The colour a slice pixel is drawn in: the colour map at p, or the slice layer's grey when
/// unknown (the same bytes as the 3D slice's texture).
QRgb slicePixelColor(ColorMapName color_map, float probability, bool unknown);

}  // namespace pvgrid::widgets
