#pragma once
/// \file CursorProbe.h
/// The world position on the surface under the mouse in either view of a SideBySideView (the
/// depth buffer at the cursor, so it follows every mouse move cheaply), for the status bar. While
/// a drag orbits the camera the position is that of the pixel under the cursor, as drawn.

#include <QObject>
#include <QPoint>
#include <QString>

#include <memory>
#include <optional>

#include <Eigen/Core>

namespace pvgrid::widgets {

class SceneView;
class SideBySideView;

/// Reports what is under the mouse in the cloud view and the map view.
class CursorProbe : public QObject {
  Q_OBJECT
 public:
  /// Watches both views of `views`.
  explicit CursorProbe(SideBySideView& views, QObject* parent = nullptr);
  ~CursorProbe() override;

  /// Entry point: probes `view_pixel` (Qt coordinates) of `view`, emits positionChanged and
  /// textChanged and returns the surface point (none over background).
  std::optional<Eigen::Vector3d> probe(SceneView& view, const QPoint& view_pixel);
  /// The last position (none: the mouse is over background or outside the views).
  const std::optional<Eigen::Vector3d>& position() const { return position_; }
  /// The status text of a position ("map: x 1.234  y ...", "" for none).
  static QString textOf(const std::optional<Eigen::Vector3d>& position, const QString& view_name);

 signals:
  /// The surface point under the mouse changed (`on_surface` false: none; `world` undefined).
  void positionChanged(bool on_surface, const Eigen::Vector3d& world);
  /// The status text changed (empty when the mouse is over no surface).
  void textChanged(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  struct Private;
  void watch(SceneView& view, const QString& name);
  void report(const std::optional<Eigen::Vector3d>& position, const QString& name);

  std::optional<Eigen::Vector3d> position_;
  QString text_;
  std::unique_ptr<Private> d_;
};

}  // namespace pvgrid::widgets
